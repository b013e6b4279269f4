// The paper's worked example: Fig. 2 route (RIL and the paper's own prose) -> Fig. 4.
#include "test_util.h"

namespace ril_interpreter {
namespace {

const std::string kGolden = RIL_GOLDEN_DIR;

TEST(Golden, RilRouteGivesFig4ByteForByte) {
  const SymbolicRoute route = interpret(readFile(kGolden + "/fig2_townhall_to_railway.ril"));
  EXPECT_EQ(route.language, Language::kRil);
  EXPECT_TRUE(route.executable);
  EXPECT_EQ(route.segment_count, 6u);
  EXPECT_EQ(formatFig4(route, shippedInterpreter().lexicon()),
            readFile(kGolden + "/fig4_townhall_to_railway.sym"));
  EXPECT_EQ(countSeverity(route, Severity::kWarning) + countSeverity(route, Severity::kError), 0);
}

TEST(Golden, EnglishParagraphGivesFig4ByteForByte) {
  const SymbolicRoute route = interpret(readFile(kGolden + "/fig2_townhall_to_railway.en"));
  EXPECT_EQ(route.language, Language::kEnglish);
  EXPECT_TRUE(route.executable);
  EXPECT_EQ(formatFig4(route, shippedInterpreter().lexicon()),
            readFile(kGolden + "/fig4_townhall_to_railway.sym"));
  EXPECT_EQ(countSeverity(route, Severity::kError), 0);
}

TEST(Golden, RepositoryCopyMatchesSharedGolden) {
  // CI checks the repository's copy against ../shared/golden when that folder is beside it.
  const std::string shared = kGolden + "/../../../../shared/golden";
  std::ifstream probe(shared + "/fig4_townhall_to_railway.sym");
  if (!probe) GTEST_SKIP() << "no shared/golden beside the repository";
  for (const char* name : {"fig2_townhall_to_railway.ril", "fig2_townhall_to_railway.en",
                           "fig4_townhall_to_railway.sym"})
    EXPECT_EQ(readFile(kGolden + "/" + name), readFile(shared + "/" + name)) << name;
}

TEST(Golden, ActionsCarryTheirSourceInstruction) {
  const std::string text = readFile(kGolden + "/fig2_townhall_to_railway.ril");
  const SymbolicRoute route = interpret(text);
  ASSERT_EQ(route.actions.size(), 18u);
  EXPECT_EQ(route.sourceOf(route.actions[4]), "$PASS(KarStadt, RIGHT)");
  EXPECT_EQ(route.instructions[route.actions[4].instruction].pos.line, 5u);
  EXPECT_EQ(route.instructions[route.actions[4].instruction].pos.column, 1u);
  EXPECT_EQ(route.sourceOf(route.actions.back()), "$STOP(LEFT, RailwayStation)");
}

}  // namespace
}  // namespace ril_interpreter
