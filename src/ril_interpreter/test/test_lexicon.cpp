// The shipped knowledge base against CITY.md, and the loader's error reports.
#include "test_util.h"

namespace ril_interpreter {
namespace {

const Lexicon& lexicon() { return shippedInterpreter().lexicon(); }

const std::string kMinimal = R"(commands:
  START: {syntax: "[Pre1|Direction], Landmark1", action: BE_AT, relation: LOC, region: AT}
  STOP: {syntax: "Pre1|Direction, Landmark1", action: BE_AT, relation: LOC, region: AT}
  BE: {syntax: "Pre1|Direction, Landmark1", action: BE_AT, relation: LOC, region: AT}
  GO: {syntax: "[Count], [Pre1|Direction], [Landmark1]", action: GO, relation: TO, region: FORWARD}
  CROSS: {syntax: "Landmark1", action: GO, relation: VIA, region: ACROSS}
  PASS: {syntax: "Landmark1, [Direction]", action: VIEW, relation: LOC, region: NEAR}
  FOLLOW: {syntax: "Pre, Landmark2", action: GO, relation: ALONG, region: AT}
  ROTATE: {syntax: "Direction, Pre, Landmark", action: CH_ORIENT, relation: TO, region: FORWARD}
  TURN: {syntax: "Direction", action: CH_ORIENT, relation: TO, region: FORWARD}
directions:
  LEFT: [left]
  FORWARD: [ahead]
prepositions:
  AT: {relation: LOC, class: location, region: AT, words: [at]}
counts:
  2: [second]
landmarks:
  - {name: Lidl, class: Symbol, definite: true, appearance: lidl, synonyms: [Lidl store]}
english:
  verbs: {GO: [go]}
  weak_verbs: [is]
  continuation: [keep]
  clause_breaks: [and]
  until: [until]
  destination: [destination]
  determiners: [the]
)";

int errorLine(const std::string& yaml, std::string* reason) {
  try {
    Lexicon::fromString(yaml, "test.yaml");
  } catch (const LexiconError& e) {
    *reason = e.reason();
    EXPECT_EQ(e.file(), "test.yaml");
    return e.line();
  }
  ADD_FAILURE() << "no LexiconError";
  return -1;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Lexicon, HoldsEveryLandmarkOfTheCityWithItsClass) {
  struct Expected {
    const char* name;
    FeatureClass feature_class;
    bool definite;
  };
  // CITY.md's landmark table.
  for (const Expected& e : {Expected{"TownHall", FeatureClass::kShape, true},
                            Expected{"KarStadt", FeatureClass::kSymbol, true},
                            Expected{"Lidl", FeatureClass::kSymbol, true},
                            Expected{"BurgerKing", FeatureClass::kSymbol, true},
                            Expected{"Parking", FeatureClass::kColor, true},
                            Expected{"RailwayStation", FeatureClass::kShape, true},
                            Expected{"McDonalds", FeatureClass::kSymbol, true},
                            Expected{"Saturn", FeatureClass::kSymbol, true},
                            Expected{"Building", FeatureClass::kTexture, false},
                            Expected{"CrossRoads", FeatureClass::kColor, false}}) {
    const auto index = lexicon().findLandmark(e.name);
    ASSERT_TRUE(index) << e.name;
    const LandmarkEntry& entry = lexicon().landmarks()[*index];
    EXPECT_EQ(entry.feature_class, e.feature_class) << e.name;
    EXPECT_EQ(entry.definite, e.definite) << e.name;
    EXPECT_FALSE(entry.appearance_model.empty()) << e.name;
  }
}

TEST(Lexicon, SynonymsNameTheirLandmark) {
  for (const auto& [phrase, name] :
       {std::pair{"the Karstadt store", "KarStadt"}, std::pair{"Burger King restaurant", "BurgerKing"},
        std::pair{"railway station", "RailwayStation"}, std::pair{"parking place", "Parking"},
        std::pair{"McDonald's", "McDonalds"}, std::pair{"town-hall", "TownHall"},
        std::pair{"LIDL SUPERMARKET", "Lidl"}}) {
    EXPECT_EQ(script(std::string("$PASS(") + phrase + ")"),
              script(std::string("$PASS(") + name + ")"))
        << phrase;
  }
}

TEST(Lexicon, EveryCommandHasTable1Syntax) {
  EXPECT_EQ(lexicon().command(Command::kGo).syntax_text,
            "$GO([Count], [Pre1|Direction], [Landmark1], [Pre2], [Landmark2])");
  EXPECT_EQ(lexicon().command(Command::kTurn).syntax_text,
            "$TURN([Count], [Pre1], Direction, [Pre2], [Landmark])");
  EXPECT_EQ(lexicon().command(Command::kFollow).syntax_text, "$FOLLOW([Landmark1], Pre, Landmark2)");
  const CommandSpec& stop = lexicon().command(Command::kStop);
  ASSERT_EQ(stop.syntax.size(), 4u);
  EXPECT_FALSE(stop.syntax[0].optional);
  EXPECT_EQ(stop.syntax[0].kinds, kSlotPre | kSlotDirection);
  EXPECT_TRUE(stop.syntax[2].optional);
}

TEST(Lexicon, MinimalLexiconLoads) {
  const Lexicon lex = Lexicon::fromString(kMinimal, "minimal.yaml");
  EXPECT_EQ(lex.landmarks().size(), 1u);
  const Interpreter interpreter(Lexicon::fromString(kMinimal, "minimal.yaml"));
  EXPECT_EQ(formatFig4(interpreter.interpret("$PASS(Lidl store, LEFT)"), interpreter.lexicon()),
            "1-!VIEW(x,p1);;LOC(p1,LEFT(LM1,rsys1));;LM1( Lidl,Symbol)\n");
}

TEST(Lexicon, ErrorsNameTheLineAndTheReason) {
  std::string reason;
  EXPECT_EQ(errorLine(replaced(kMinimal, "class: Symbol", "class: Smell"), &reason), 19);
  EXPECT_NE(reason.find("must be one of Shape, Color, Symbol, Texture"), std::string::npos) << reason;

  EXPECT_EQ(errorLine(replaced(kMinimal, "  TURN: {syntax: \"Direction\", action: CH_ORIENT, relation: TO, region: FORWARD}\n", ""), &reason), 2);
  EXPECT_NE(reason.find("command TURN is missing"), std::string::npos) << reason;

  EXPECT_EQ(errorLine(replaced(kMinimal, "action: VIEW", "action: LOOK"), &reason), 7);
  EXPECT_NE(reason.find("BE_AT, GO, VIEW or CH_ORIENT"), std::string::npos) << reason;

  EXPECT_EQ(errorLine(replaced(kMinimal, "\"Direction\", action", "\"Heading\", action"), &reason), 10);
  EXPECT_NE(reason.find("not Count, Pre, Direction or Landmark"), std::string::npos) << reason;

  EXPECT_EQ(errorLine(replaced(kMinimal, "synonyms: [Lidl store]", "synonyms: [Lidl store], colour: blue"), &reason), 19);
  EXPECT_NE(reason.find("unknown key 'colour'"), std::string::npos) << reason;

  EXPECT_EQ(errorLine(replaced(kMinimal, "  2: [second]", "  2: [second, 2nd]\n  3: [2nd]"), &reason), 18);
  EXPECT_NE(reason.find("already has another"), std::string::npos) << reason;

  EXPECT_EQ(errorLine(replaced(kMinimal, "relation: LOC, region: AT}\n  STOP", "relation: LOC, region: AT, defaults: {Landmark1: Nowhere}}\n  STOP"), &reason), 2);
  EXPECT_NE(reason.find("default 'Nowhere'"), std::string::npos) << reason;

  const int yaml_line = errorLine(replaced(kMinimal, "  LEFT: [left]", "  LEFT: [left"), &reason);
  EXPECT_GE(yaml_line, 12);  // where the parser notices the unclosed list
  EXPECT_LE(yaml_line, 14);
  EXPECT_NE(reason.find("not valid YAML"), std::string::npos) << reason;
}

TEST(Lexicon, TheEnglishDefaultsMustExist) {
  std::string reason;
  EXPECT_EQ(errorLine(replaced(kMinimal, "  FORWARD: [ahead]\n", ""), &reason), 12);
  EXPECT_NE(reason.find("must include FORWARD"), std::string::npos) << reason;
  // With them, English reads with any lexicon.
  const Interpreter interpreter(Lexicon::fromString(kMinimal, "minimal.yaml"));
  // This GO has no free_relation, so a walk without landmark keeps the relation TO.
  EXPECT_EQ(formatFig4(interpreter.interpret("Go ahead."), interpreter.lexicon()),
            "1-!GO(x,d1);;TO(d1,FORWARD(rsys1));;-----\n");
}

TEST(Lexicon, MissingFileIsNamed) {
  try {
    Lexicon::fromFile("/nonexistent/lexicon.yaml");
    FAIL() << "no LexiconError";
  } catch (const LexiconError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/lexicon.yaml");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace ril_interpreter
