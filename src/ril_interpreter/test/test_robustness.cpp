// The paper's robustness rules, and the positions diagnostics report.
#include <nlohmann/json.hpp>

#include "test_util.h"

namespace ril_interpreter {
namespace {

const Diagnostic* find(const SymbolicRoute& route, const std::string& part) {
  for (const Diagnostic& d : route.diagnostics)
    if (d.message.find(part) != std::string::npos) return &d;
  return nullptr;
}

TEST(Robustness, UnknownConstituentIsIgnoredAndTheRestUsed) {
  const SymbolicRoute route = interpret("$START(LEFT, TownHall)\n$PASS(Kiosk, Lidl, LEFT)\n$STOP(AT, Lidl)");
  EXPECT_TRUE(route.executable);
  ASSERT_EQ(route.actions.size(), 3u);
  EXPECT_EQ(formatFig4Line(route, route.actions[1], shippedInterpreter().lexicon()),
            "1-!VIEW(x,p2);;LOC(p2,LEFT(LM2,rsys2));;LM2( Lidl,Symbol)");
  const Diagnostic* d = find(route, "ignored 'Kiosk'");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->severity, Severity::kWarning);
  EXPECT_TRUE(d->repaired);
  EXPECT_EQ(d->pos.line, 2u);
  EXPECT_EQ(d->pos.column, 7u);
  EXPECT_EQ(d->expected, "$PASS([Pre1], Landmark1, [Direction], [Pre2], [Landmark2])");
  EXPECT_EQ(route.instructions[1].status, InstructionStatus::kRepaired);
}

TEST(Robustness, MisplacedConstituentIsIgnored) {
  // A Direction before the landmark fits no slot of $PASS.
  const SymbolicRoute route = interpret("$PASS(LEFT, Lidl)");
  const Diagnostic* d = find(route, "ignored 'LEFT': a Direction does not fit here");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->pos.column, 7u);
  EXPECT_EQ(script("$PASS(LEFT, Lidl)"), "1-!VIEW(x,p1);;LOC(p1,NEAR(LM1,rsys1));;LM1( Lidl,Symbol)\n");
}

TEST(Robustness, OneWrongInstructionRunsWithDefaultsAndIsReported) {
  const SymbolicRoute route = interpret("$START(LEFT, TownHall)\n$GO(FORWARD)\n$STOP(RailwayStation)");
  EXPECT_TRUE(route.executable);
  EXPECT_EQ(route.instructions[2].status, InstructionStatus::kWrong);
  EXPECT_EQ(formatFig4Line(route, route.actions[2], shippedInterpreter().lexicon()),
            "2-!BE_AT(x,p2);;LOC(p2,AT(LM2,rsys3));;LM2( RailwayStation,Shape)");
  const Diagnostic* d = find(route, "$STOP is missing its Pre1|Direction; using the default");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->severity, Severity::kError);
  EXPECT_TRUE(d->repaired);
  EXPECT_EQ(d->pos.line, 3u);
}

TEST(Robustness, OneUnanalysableInstructionDoesNotStopTheOthers) {
  const SymbolicRoute route =
      interpret("$START(LEFT, TownHall)\n$JUMP(over, Lidl)\n$GO(FORWARD)\n$STOP(LEFT, Lidl)");
  EXPECT_TRUE(route.executable);
  EXPECT_EQ(route.instructions[1].status, InstructionStatus::kSkipped);
  EXPECT_EQ(route.actions.size(), 3u);
  const Diagnostic* d = find(route, "unknown command 'JUMP'");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->pos.line, 2u);
  EXPECT_FALSE(d->repaired);
  EXPECT_NE(d->expected.find("START, STOP, BE, GO"), std::string::npos);
}

TEST(Robustness, TwoConsecutiveWrongInstructionsRefuseTheRoute) {
  const SymbolicRoute route =
      interpret("$START(LEFT, TownHall)\n$TURN()\nfly to the moon\n$STOP(LEFT, Lidl)");
  EXPECT_FALSE(route.executable);
  const Diagnostic* d = find(route, "route refused");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->severity, Severity::kError);
  EXPECT_NE(d->message.find("lines 2 and 3"), std::string::npos) << d->message;
  EXPECT_EQ(d->pos.line, 3u);
}

TEST(Robustness, TwoSeparatedWrongInstructionsAreBothRepaired) {
  const SymbolicRoute route =
      interpret("$START(TownHall)\n$TURN()\n$GO(FORWARD)\n$STOP(Lidl)\n");
  EXPECT_TRUE(route.executable);
  EXPECT_EQ(countSeverity(route, Severity::kError), 2);
}

TEST(Robustness, EmptyAndCommentOnlyRoutesAreRefused) {
  for (const char* text : {"", "   \n\n", "# only a comment\n;;\n"}) {
    const SymbolicRoute route = interpret(text);
    EXPECT_FALSE(route.executable) << text;
    EXPECT_NE(find(route, "no instructions"), nullptr) << text;
  }
}

TEST(Robustness, OversizedRouteIsRefusedWithTheLimit) {
  const Interpreter small(Lexicon::fromFile(RIL_DEFAULT_LEXICON), InterpreterOptions{32});
  const SymbolicRoute route = small.interpret("$START(LEFT, TownHall)\n$STOP(LEFT, RailwayStation)\n");
  EXPECT_FALSE(route.executable);
  ASSERT_EQ(route.diagnostics.size(), 1u);
  EXPECT_EQ(route.diagnostics[0].expected, "at most 32 bytes");
  EXPECT_TRUE(route.actions.empty());
}

TEST(Robustness, PunctuationSlipsAreRepairedWithWarnings) {
  const SymbolicRoute route = interpret("GO(FORWARD)\n$TURN RIGHT\n$PASS(Lidl, LEFT\n$STOP(AT, Lidl)) now");
  EXPECT_TRUE(route.executable);
  EXPECT_EQ(route.actions.size(), 4u);
  EXPECT_NE(find(route, "'$' missing"), nullptr);
  EXPECT_NE(find(route, "'(' missing"), nullptr);
  EXPECT_NE(find(route, "')' missing"), nullptr);
  const Diagnostic* trailing = find(route, "ignored text after ')'");
  ASSERT_NE(trailing, nullptr);
  EXPECT_EQ(trailing->pos.line, 4u);
  EXPECT_EQ(trailing->pos.column, 16u);
}

TEST(Robustness, ColumnsCountCharactersNotBytes) {
  // "Straße" has a two-byte character: "Kiosk" starts at character 15 (byte 16).
  const SymbolicRoute route = interpret("$PASS(Straße, Kiosk, Lidl)");
  const Diagnostic* d = find(route, "ignored 'Kiosk'");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->pos.column, 15u);
}

TEST(Robustness, ArbitraryBytesNeverThrow) {
  std::string noise;
  uint32_t x = 12345;
  for (int i = 0; i < 20000; ++i) {
    x = x * 1103515245u + 12345u;
    noise.push_back(static_cast<char>(x >> 16));
  }
  for (size_t len : {size_t{1}, size_t{17}, size_t{999}, noise.size()}) {
    EXPECT_NO_THROW({
      const SymbolicRoute route = interpret(noise.substr(0, len));
      formatFig4(route, shippedInterpreter().lexicon());
      routeToJson(route, shippedInterpreter().lexicon());
    });
  }
}

// Bytes that are not UTF-8 (here in an ignored word, which its diagnostic quotes) still give
// a JSON document a strict parser reads, the word's bytes replaced by U+FFFD.
TEST(Robustness, JsonOfBytesNotUtf8IsValid) {
  const SymbolicRoute route = interpret("$START(LEFT, TownHall)\n$GO(\xff\xfe LEFT)\n$STOP(LEFT, TownHall)\n");
  const std::string text = routeToJson(route, shippedInterpreter().lexicon());
  nlohmann::json doc;
  ASSERT_NO_THROW(doc = nlohmann::json::parse(text));
  bool quoted = false;
  for (const auto& d : doc["diagnostics"])
    quoted = quoted || d["message"].get<std::string>().find("\xef\xbf\xbd") != std::string::npos;
  EXPECT_TRUE(quoted) << text;
  EXPECT_EQ(doc["actions"].size(), route.actions.size());
}

}  // namespace
}  // namespace ril_interpreter
