// Every command and argument form of Table 1, against the script docs/ril.md specifies.
#include "test_util.h"

namespace ril_interpreter {
namespace {

struct Case {
  const char* ril;
  const char* script;  // expected Fig. 4 lines, each ended by '\n'
};

class Table1 : public ::testing::TestWithParam<Case> {};

TEST_P(Table1, GivesTheDocumentedScript) {
  const SymbolicRoute route = interpret(GetParam().ril);
  EXPECT_EQ(formatFig4(route, shippedInterpreter().lexicon()), GetParam().script)
      << GetParam().ril;
  for (const Diagnostic& d : route.diagnostics) {
    // Only the "no $START" / "no $STOP" notes of a one-line route are expected.
    EXPECT_EQ(d.severity, Severity::kWarning) << d.message;
    EXPECT_NE(d.message.find("the route has no $"), std::string::npos) << d.message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Commands, Table1,
    ::testing::Values(
        // $START([Pre1|Direction], Landmark1, [Pre2], [Landmark2])
        Case{"$START(TownHall)", "1-!BE_AT(x,p1);;LOC(p1,AT(LM1,rsys1));;LM1( TownHall,Shape)\n"},
        Case{"$START(LEFT, TownHall)",
             "1-!BE_AT(x,p1);;LOC(p1,LEFT(LM1,rsys1));;LM1( TownHall,Shape)\n"},
        Case{"$START(NEAR, TownHall)",
             "1-!BE_AT(x,p1);;LOC(p1,NEAR(LM1,rsys1));;LM1( TownHall,Shape)\n"},
        Case{"$START(LEFT, TownHall, BEHIND, Building)",
             "1-!BE_AT(x,p1);;LOC(p1,LEFT(LM1,rsys1)),LOC(p1,BACK(LM2,rsys1));;"
             "LM1( TownHall,Shape),LM2( Building,Texture)\n"},
        // $STOP(Pre1|Direction, Landmark1, [Pre2], [Landmark2])
        Case{"$STOP(LEFT, RailwayStation)",
             "1-!BE_AT(x,p1);;LOC(p1,LEFT(LM1,rsys1));;LM1( RailwayStation,Shape)\n"},
        Case{"$STOP(AT, Parking)", "1-!BE_AT(x,p1);;LOC(p1,AT(LM1,rsys1));;LM1( Parking,Color)\n"},
        Case{"$STOP(BETWEEN, Lidl, AND, KarStadt)",
             "1-!BE_AT(x,p1);;LOC(p1,BETWEEN(LM1,LM2,rsys1));;LM1( Lidl,Symbol),LM2( KarStadt,Symbol)\n"},
        // $BE(Pre1|Direction, Landmark1, [Pre2], [Landmark2])
        Case{"$BE(AT, CrossRoads)", "1-!BE_AT(x,p1);;LOC(p1,AT(LM1,rsys1));;LM1( CrossRoads,Color)\n"},
        Case{"$BE(RIGHT, Saturn, FRONT, Building)",
             "1-!BE_AT(x,p1);;LOC(p1,RIGHT(LM1,rsys1)),LOC(p1,FRONT(LM2,rsys1));;"
             "LM1( Saturn,Symbol),LM2( Building,Texture)\n"},
        // $GO([Count], [Pre1|Direction], [Landmark1], [Pre2], [Landmark2])
        Case{"$GO()", "1-!GO(x,d1);;LOC(d1,FORWARD(rsys1));;-----\n"},
        Case{"$GO(FORWARD)", "1-!GO(x,d1);;LOC(d1,FORWARD(rsys1));;-----\n"},
        Case{"$GO(LEFT)", "1-!GO(x,d1);;LOC(d1,LEFT(rsys1));;-----\n"},
        Case{"$GO(2, RIGHT)", "1-!GO(x,d1);;TO(d1,RIGHT(NTH(2),rsys1));;-----\n"},
        Case{"$GO(FORWARD, CrossRoads)",
             "1-!GO(x,d1);;TO(d1,FORWARD(LM1,rsys1));;LM1( CrossRoads,Color)\n"},
        Case{"$GO(TO, Lidl)", "1-!GO(x,d1);;TO(d1,FORWARD(LM1,rsys1));;LM1( Lidl,Symbol)\n"},
        Case{"$GO(CrossRoads)", "1-!GO(x,d1);;TO(d1,FORWARD(LM1,rsys1));;LM1( CrossRoads,Color)\n"},
        Case{"$GO(INTO, Parking)", "1-!GO(x,d1);;TO(d1,IN(LM1,rsys1));;LM1( Parking,Color)\n"},
        Case{"$GO(FROM, TownHall, TO, Lidl)",
             "1-!GO(x,d1);;FROM(d1,AT(LM1,rsys1)),TO(d1,FORWARD(LM2,rsys1));;"
             "LM1( TownHall,Shape),LM2( Lidl,Symbol)\n"},
        Case{"$GO(FORWARD, CrossRoads, PAST, Lidl)",
             "1-!GO(x,d1);;TO(d1,FORWARD(LM1,rsys1)),VIA(d1,PAST(LM2,rsys1));;"
             "LM1( CrossRoads,Color),LM2( Lidl,Symbol)\n"},
        Case{"$GO(1, LEFT, CrossRoads)",
             "1-!GO(x,d1);;TO(d1,LEFT(NTH(1),LM1,rsys1));;LM1( CrossRoads,Color)\n"},
        // $CROSS([Pre1], Landmark1, [Pre2], [Landmark2])
        Case{"$CROSS(Street)", "1-!GO(x,d1);;VIA(d1,ACROSS(LM1,rsys1));;LM1( Street,Color)\n"},
        Case{"$CROSS(ACROSS, CrossRoads)",
             "1-!GO(x,d1);;VIA(d1,ACROSS(LM1,rsys1));;LM1( CrossRoads,Color)\n"},
        Case{"$CROSS(Street, AT, CrossRoads)",
             "1-!GO(x,d1);;VIA(d1,ACROSS(LM1,rsys1)),LOC(d1,AT(LM2,rsys1));;"
             "LM1( Street,Color),LM2( CrossRoads,Color)\n"},
        Case{"$CROSS(THROUGH, Parking)", "1-!GO(x,d1);;VIA(d1,IN(LM1,rsys1));;LM1( Parking,Color)\n"},
        // $PASS([Pre1], Landmark1, [Direction], [Pre2], [Landmark2])
        Case{"$PASS(Lidl)", "1-!VIEW(x,p1);;LOC(p1,NEAR(LM1,rsys1));;LM1( Lidl,Symbol)\n"},
        Case{"$PASS(KarStadt, RIGHT)", "1-!VIEW(x,p1);;LOC(p1,RIGHT(LM1,rsys1));;LM1( KarStadt,Symbol)\n"},
        Case{"$PASS(BY, Lidl, LEFT)", "1-!VIEW(x,p1);;LOC(p1,LEFT(LM1,rsys1));;LM1( Lidl,Symbol)\n"},
        Case{"$PASS(BETWEEN, Lidl, AND, KarStadt)",
             "1-!VIEW(x,p1);;LOC(p1,BETWEEN(LM1,LM2,rsys1));;LM1( Lidl,Symbol),LM2( KarStadt,Symbol)\n"},
        Case{"$PASS(Building, LEFT, NEAR, CrossRoads)",
             "1-!VIEW(x,p1);;LOC(p1,LEFT(LM1,rsys1)),LOC(p1,NEAR(LM2,rsys1));;"
             "LM1( Building,Texture),LM2( CrossRoads,Color)\n"},
        // $FOLLOW([Landmark1], Pre, Landmark2)
        Case{"$FOLLOW(Street, TO, CrossRoads)",
             "1-!GO(x,d1);;ALONG(d1,AT(LM1,rsys1)),TO(d1,AT(LM2,rsys1));;"
             "LM1( Street,Color),LM2( CrossRoads,Color)\n"},
        Case{"$FOLLOW(UNTIL, Saturn)", "1-!GO(x,d1);;TO(d1,AT(LM1,rsys1));;LM1( Saturn,Symbol)\n"},
        // $ROTATE(Direction, Pre, Landmark)
        Case{"$ROTATE(LEFT, AROUND, TownHall)",
             "1-!CH_ORIENT(x,d1);;TO(d1,LEFT(rsys1)),AROUND(d1,AT(LM1,rsys1));;LM1( TownHall,Shape)\n"},
        // $TURN([Count], [Pre1], Direction, [Pre2], [Landmark])
        Case{"$TURN(RIGHT)", "1-!CH_ORIENT(x,d1);;TO(d1,RIGHT(rsys1));;-----\n"},
        Case{"$TURN(BACKWARD)", "1-!CH_ORIENT(x,d1);;TO(d1,BACKWARD(rsys1));;-----\n"},
        Case{"$TURN(2, LEFT)", "1-!CH_ORIENT(x,d1);;TO(d1,LEFT(NTH(2),rsys1));;-----\n"},
        Case{"$TURN(TO, LEFT)", "1-!CH_ORIENT(x,d1);;TO(d1,LEFT(rsys1));;-----\n"},
        Case{"$TURN(LEFT, INTO, Street)",
             "1-!CH_ORIENT(x,d1);;TO(d1,LEFT(rsys1)),TO(d1,IN(LM1,rsys1));;LM1( Street,Color)\n"},
        // A turn located at a landmark: be there, then turn (as Fig. 4 lines 15-16).
        Case{"$TURN(RIGHT, AT, CrossRoads)",
             "1-!BE_AT(x,p1);;LOC(p1,AT(LM1,rsys1));;LM1( CrossRoads,Color)\n"
             "1-!CH_ORIENT(x,d1);;TO(d1,RIGHT(rsys2));;-----\n"}));

TEST(RilSyntax, CaseInsensitiveWithSynonymsAndSeparators) {
  EXPECT_EQ(script("$pass(the karstadt store, right); $Pass(Burger King restaurant, Left)\n"
                   "$be(at, parking place)  # a comment; not an instruction\n"
                   "$STOP(left, railway station)\n"),
            "1-!VIEW(x,p1);;LOC(p1,RIGHT(LM1,rsys1));;LM1( KarStadt,Symbol)\n"
            "1-!VIEW(x,p2);;LOC(p2,LEFT(LM2,rsys2));;LM2( BurgerKing,Symbol)\n"
            "1-!BE_AT(x,p3);;LOC(p3,AT(LM3,rsys3));;LM3( Parking,Color)\n"
            "1-!BE_AT(x,p4);;LOC(p4,LEFT(LM4,rsys4));;LM4( RailwayStation,Shape)\n");
}

TEST(RilSyntax, CountsAsWordsAndNumerals) {
  EXPECT_EQ(script("$GO(second, RIGHT)"), script("$GO(2, RIGHT)"));
  EXPECT_EQ(script("$TURN(3rd, LEFT)"), "1-!CH_ORIENT(x,d1);;TO(d1,LEFT(NTH(3),rsys1));;-----\n");
}

TEST(RilSyntax, SegmentsStartAtStartAndAtEachMotion) {
  const SymbolicRoute route = interpret(
      "$START(LEFT, TownHall)\n$PASS(Lidl, LEFT)\n$GO(FORWARD)\n$TURN(LEFT)\n$CROSS(Street)\n"
      "$PASS(Saturn, RIGHT)\n$FOLLOW(Street, TO, CrossRoads)\n$STOP(AT, CrossRoads)\n");
  std::vector<uint32_t> segments;
  for (const SymbolicAction& a : route.actions) segments.push_back(a.segment);
  EXPECT_EQ(segments, (std::vector<uint32_t>{1, 1, 2, 2, 3, 3, 4, 4}));
  EXPECT_EQ(route.segment_count, 4u);
}

TEST(RilSyntax, RouteWithoutStartBeginsSegmentOneWithItsFirstMotion) {
  const SymbolicRoute route = interpret("$GO(FORWARD)\n$GO(FORWARD)\n$STOP(AT, Lidl)");
  ASSERT_EQ(route.actions.size(), 3u);
  EXPECT_EQ(route.actions[0].segment, 1u);
  EXPECT_EQ(route.actions[2].segment, 2u);
}

TEST(RilSyntax, DefiniteLandmarksKeepTheirSymbolIndefiniteOnesDoNot) {
  EXPECT_EQ(script("$PASS(Lidl, LEFT)\n$PASS(CrossRoads)\n$BE(RIGHT, Lidl)\n$BE(AT, CrossRoads)"),
            "1-!VIEW(x,p1);;LOC(p1,LEFT(LM1,rsys1));;LM1( Lidl,Symbol)\n"
            "1-!VIEW(x,p2);;LOC(p2,NEAR(LM2,rsys2));;LM2( CrossRoads,Color)\n"
            "1-!BE_AT(x,p3);;LOC(p3,RIGHT(LM1,rsys3));;LM1( Lidl,Symbol)\n"
            "1-!BE_AT(x,p4);;LOC(p4,AT(LM3,rsys4));;LM3( CrossRoads,Color)\n");
}

}  // namespace
}  // namespace ril_interpreter
