// The controlled-English front end: other routes told the paper's way give the same
// instructions as their RIL versions.
#include "test_util.h"

namespace ril_interpreter {
namespace {

TEST(English, IssueExamplesReadAsRil) {
  EXPECT_EQ(canonicalRil("Go straight to the crossroads. Turn right. Pass the Karstadt store on your right."),
            "$GO(FORWARD, CrossRoads)\n$TURN(RIGHT)\n$PASS(KarStadt, RIGHT)\n");
}

TEST(English, ExperimentOneRouteMatchesItsRil) {
  // CITY.md, experiment 1: railway station to McDonald's.
  const std::string ril =
      "$START(RIGHT, RailwayStation)\n$GO(FORWARD, CrossRoads)\n$GO(FORWARD)\n"
      "$PASS(Parking, LEFT)\n$BE(AT, CrossRoads)\n$TURN(LEFT)\n$GO(FORWARD)\n"
      "$BE(AT, CrossRoads)\n$TURN(RIGHT)\n$GO(FORWARD)\n$STOP(LEFT, McDonalds)\n";
  const std::string english =
      "Start with the railway station on your right. Walk to the crossroads. "
      "Cross the street and go straight on, pass the car park on the left, and walk on until "
      "you reach the next crossroads. There, turn left. Walk straight ahead until the next "
      "crossroads and turn right. Keep walking until McDonald's is on your left.";
  const SymbolicRoute route = interpret(english);
  EXPECT_TRUE(route.executable);
  EXPECT_EQ(countSeverity(route, Severity::kError), 0);
  EXPECT_EQ(formatFig4(route, shippedInterpreter().lexicon()), script(ril));
}

TEST(English, CountsBindToTheirDirection) {
  EXPECT_EQ(canonicalRil("First, take the second right. Then turn left at the third crossroads."),
            "$GO(2, RIGHT)\n$TURN(LEFT, AT, CrossRoads)\n");
}

TEST(English, BetweenTakesBothLandmarks) {
  EXPECT_EQ(canonicalRil("Walk on. You are now between the Lidl and the Karstadt store."),
            "$GO()\n$STOP(BETWEEN, Lidl, KarStadt)\n");
}

TEST(English, EllipsisBorrowsThePreviousVerb) {
  EXPECT_EQ(canonicalRil("Go straight on, pass a building on the left and the Saturn store on the right."),
            "$GO(FORWARD)\n$PASS(Building, LEFT)\n$PASS(Saturn, RIGHT)\n");
}

TEST(English, FollowRotateAndCross) {
  EXPECT_EQ(canonicalRil("Follow the road to the crossroads. Rotate left around the town hall. "
                         "Cross the parking lot."),
            "$FOLLOW(Street, TO, CrossRoads)\n$ROTATE(LEFT, AROUND, TownHall)\n$CROSS(Parking)\n");
}

TEST(English, FollowToALandmarkKeepsItsPreposition) {
  EXPECT_EQ(canonicalRil("Follow to the Lidl."), "$FOLLOW(TO, Lidl)\n");
}

TEST(English, AWalkWithItsOwnEndIsNotEndedByTheNext) {
  // Discourse rule 1 ends an open walk ("walk on, ..., and move to the crossroads"); a walk
  // that went to a landmark is over, and the next motion is a walk of its own.
  EXPECT_EQ(canonicalRil("Go straight to the crossroads. Walk to the Lidl."),
            "$GO(FORWARD, CrossRoads)\n$GO(TO, Lidl)\n");
  EXPECT_EQ(canonicalRil("Walk on, pass the Lidl on the left, and move to the next crossroads."),
            "$GO()\n$PASS(Lidl, LEFT)\n$STOP(AT, CrossRoads)\n");
}

TEST(English, ClauseWithoutVerbIsReported) {
  const SymbolicRoute route = interpret("The Lidl supermarket, quickly.");
  ASSERT_FALSE(route.diagnostics.empty());
  EXPECT_NE(route.diagnostics[0].message.find("no route verb"), std::string::npos);
  EXPECT_EQ(route.diagnostics[0].pos.column, 1u);
}

TEST(English, TwoConsecutiveWrongClausesRefuseTheRoute) {
  const SymbolicRoute route = interpret("Begin at the town hall. Turn at once. Pass on the left. Stop at the Lidl.");
  EXPECT_FALSE(route.executable);
}

TEST(English, LanguageCanBeForced) {
  const SymbolicRoute as_english = interpret("Walk to the Lidl.", Language::kEnglish);
  EXPECT_EQ(as_english.language, Language::kEnglish);
  EXPECT_EQ(as_english.actions.size(), 1u);
  const SymbolicRoute as_ril = interpret("Walk to the Lidl.", Language::kRil);
  EXPECT_EQ(as_ril.language, Language::kRil);
  EXPECT_TRUE(as_ril.actions.empty());
}

}  // namespace
}  // namespace ril_interpreter
