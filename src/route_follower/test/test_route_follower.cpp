// The route follower's grounding of routes (Fig. 2, experiment 1, a counted turn) in a
// kinematic stand-in for the city: the robot moves straight to each goal, perception reports
// every landmark of CITY.md's table ahead within camera range. The routes come from the
// interpreter, as the node gets them (ril_msgs), so this is the follower's logic on the real
// symbolic scripts; the whole stack walks them in tests/ (rostest).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "route_follower/route_follower.h"
#include "route_follower/msg_conversion.h"
#include "ril_interpreter/interpreter.h"
#include "ril_interpreter/msg_conversion.h"

namespace route_follower {
namespace {

constexpr double kPitch = 2.0;             // CITY.md defaults
constexpr double kFacade = 0.4 + 0.15;     // street half-width + pavement: facades off the centre line

struct Thing {
  std::string name;
  bool definite;
  double x, y;  // world
};

// CITY.md's landmarks where their facades face the streets, and the 16 crossroads.
std::vector<Thing> city() {
  std::vector<Thing> t = {
      {"TownHall", true, -kFacade, 0.5 * kPitch},         {"KarStadt", true, 0.5 * kPitch, kPitch - kFacade},
      {"Lidl", true, 0.5 * kPitch, kPitch + kFacade},     {"BurgerKing", true, 1.5 * kPitch, kPitch - kFacade},
      {"Parking", true, 2.5 * kPitch, kPitch + kFacade},  {"RailwayStation", true, 3 * kPitch + kFacade, 0.5 * kPitch},
      {"McDonalds", true, 2 * kPitch - kFacade, 2.5 * kPitch}, {"Saturn", true, 0.5 * kPitch, 2 * kPitch + kFacade},
      {"Building", false, 1.5 * kPitch, kPitch + kFacade},     {"Building", false, 2.5 * kPitch, kPitch - kFacade}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) t.push_back({"CrossRoads", false, i * kPitch, j * kPitch});
  return t;
}

std::vector<RouteAction> interpret(const std::string& text) {
  const ril_interpreter::Interpreter interpreter(ril_interpreter::Lexicon::fromFile(RIL_LEXICON));
  const ril_interpreter::SymbolicRoute route = interpreter.interpret(text);
  return routeFromMsg(ril_interpreter::toMsg(route, interpreter.lexicon()));
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Walk {
  bool finished = false, success = false;
  std::string reason;
  ril_common::Pose2 end;  // world
  std::vector<std::string> log;
  std::vector<ViewOutcome> views;
};

// Walks `route` from world pose `start`. Odometry (the follower's frame) starts at the start
// pose, as on the robot. `hidden`: a landmark perception never reports. `crossroads_bias`: the
// crossroads' anchors lie this far beyond their centres along the ray they were last seen on
// (m), as anchoring's do
// (up to 0.35 m in the simulated city).
// `turn_short`: a turn of more than 0.5 rad ends this share of it short, as the humanoid's turns
// on the spot do.
// `range`: how far perception sees (m).
// `restart_every`: every so many ticks the follower is made anew and resumes the last one's
// saved progress (a respawned node); 0: never.
Walk walk(const std::vector<RouteAction>& route, ril_common::Pose2 start, const std::string& hidden = "", unsigned seed = 1,
          double crossroads_bias = 0, double turn_short = 0, double range = 3.5, int restart_every = 0) {
  RouteFollower follower(route);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.02);  // m, anchoring's error at a few metres
  const double c = std::cos(start.yaw), s = std::sin(start.yaw);
  const auto toOdom = [&](double x, double y) {
    return std::pair<double, double>{c * (x - start.x) + s * (y - start.y), -s * (x - start.x) + c * (y - start.y)};
  };
  ril_common::Pose2 robot{0, 0, 0};  // odom
  std::optional<ril_common::Pose2> goal;
  double stop_yaw = 0;   // where the robot's turn to the goal ends
  std::vector<SeenLandmark> anchors;
  const std::vector<Thing> things = city();
  std::vector<std::pair<double, double>> offsets(things.size());  // each anchor's own error
  Walk run;
  for (int tick = 0; tick < 20000 && !run.finished; ++tick) {
    FollowerInput in;
    in.time = tick * 0.1;
    // Perception: what lies ahead within 3.5 m and 35 degrees; anchors are kept once seen.
    for (size_t k = 0; k < things.size(); ++k) {
      if (things[k].name == hidden) continue;
      const auto [x, y] = toOdom(things[k].x, things[k].y);
      const double dx = x - robot.x, dy = y - robot.y;
      const double bearing = ril_common::wrapAngle(std::atan2(dy, dx) - robot.yaw);
      if (std::hypot(dx, dy) > range || std::abs(bearing) > 0.61) continue;
      // Seen again: re-estimated, off along the latest ray (anchoring fuses every view).
      const double bias = things[k].name == "CrossRoads" ? crossroads_bias / std::hypot(dx, dy) : 0.0;
      auto a = std::find_if(anchors.begin(), anchors.end(), [&](const SeenLandmark& l) { return l.id == int(k); });
      if (a == anchors.end()) {
        anchors.push_back({int(k), "", things[k].name, things[k].definite, 0, 0, 0.9});
        a = anchors.end() - 1;
        offsets[k] = {noise(rng), noise(rng)};
      }
      a->x = x + bias * dx + offsets[k].first;
      a->y = y + bias * dy + offsets[k].second;
    }
    in.robot = robot;
    in.landmarks = anchors;
    in.standing = !goal;
    if (restart_every > 0 && tick > 0 && tick % restart_every == 0) {
      const std::string progress = follower.saveProgress();
      follower = RouteFollower(route);
      follower.resume(progress);
    }
    const FollowerOutput out = follower.update(in);
    if (out.goal) {
      goal = out.goal;
      const double turn = ril_common::wrapAngle(goal->yaw - robot.yaw);
      stop_yaw = std::abs(turn) > 0.5 ? ril_common::wrapAngle(goal->yaw - turn_short * turn) : goal->yaw;
    }
    run.finished = out.finished;
    run.success = out.success;
    run.reason = out.reason;
    if (goal) {  // 0.012 m and 0.05 rad per tick: about the humanoid's pace
      const double dx = goal->x - robot.x, dy = goal->y - robot.y, d = std::hypot(dx, dy);
      if (d > 0.012) {
        robot.x += 0.012 * dx / d, robot.y += 0.012 * dy / d;
      } else {
        robot.x = goal->x, robot.y = goal->y;
        const double e = ril_common::wrapAngle(stop_yaw - robot.yaw);
        robot.yaw = std::abs(e) > 0.05 ? ril_common::wrapAngle(robot.yaw + std::copysign(0.05, e)) : stop_yaw;
        if (robot.yaw == stop_yaw) goal.reset();
      }
    }
  }
  run.end = {start.x + c * robot.x - s * robot.y, start.y + s * robot.x + c * robot.y,
             ril_common::wrapAngle(start.yaw + robot.yaw)};
  run.log = follower.log();
  run.views = follower.views();
  return run;
}

// CITY.md's criterion for a destination facing a street along y (x = street_x).
void expectAtFacade(const Walk& run, double street_x, double facade_y, double heading) {
  EXPECT_NEAR(run.end.x, street_x, 0.15);
  EXPECT_LE(std::abs(run.end.y - facade_y), 0.25 * kPitch);
  EXPECT_NEAR(ril_common::wrapAngle(run.end.yaw - heading), 0.0, 0.25);
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

TEST(RouteFollower, Fig2IsGroundedIntoThePaperProcedures) {
  const RouteFollower follower(interpret(readFile(FIG2_RIL)));
  const std::vector<std::string> expected = {
      "segment 2: walk to crossroads #1",
      "segment 2: turn right",
      "segment 3: walk to crossroads #1; expect KarStadt RIGHT; expect Lidl LEFT",
      "segment 4: walk to crossroads #1; expect Building LEFT; expect BurgerKing RIGHT",
      "segment 5: walk to crossroads #1; expect Building RIGHT; expect Parking LEFT",
      "segment 5: turn right",
      "segment 6: walk until RailwayStation on the LEFT (destination)"};
  EXPECT_EQ(follower.plan(), expected);
  EXPECT_EQ(follower.segmentCount(), 6);
}

TEST(RouteFollower, Fig2EndsAtTheRailwayStation) {
  // CITY.md: start on x=0 between I(0,0) and I(0,1), heading north.
  const Walk run = walk(interpret(readFile(FIG2_RIL)), {0.0, 0.5 * kPitch, M_PI / 2});
  ASSERT_TRUE(run.finished) << joined(run.log);
  EXPECT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  expectAtFacade(run, 3 * kPitch, 0.5 * kPitch, -M_PI / 2);  // heading south, station on the left
  int confirmed = 0;
  for (const ViewOutcome& v : run.views)
    if (v.name == "KarStadt" || v.name == "Lidl" || v.name == "BurgerKing" || v.name == "Parking") {
      EXPECT_TRUE(v.confirmed) << v.text();
      ++confirmed;
    }
  EXPECT_EQ(confirmed, 4);
}

TEST(RouteFollower, Fig2EndsAtTheRailwayStationWithCrossroadsAnchoredTooFar) {
  // Each crossroads 0.35 m beyond its centre: the robot turns off the middle of each crossroads
  // and must find the middle of the new street again (from the next crossroads, sideways).
  const Walk run = walk(interpret(readFile(FIG2_RIL)), {0.0, 0.5 * kPitch, M_PI / 2}, "", 1, 0.35);
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  expectAtFacade(run, 3 * kPitch, 0.5 * kPitch, -M_PI / 2);
}

TEST(RouteFollower, ATurnThatEndsShortIsAskedForAgain) {
  // Every turn on the spot ends 30 % short: the robot stands, its plan done, off the goal's
  // heading; the follower sends the turn's goal again instead of waiting for ever.
  const Walk run = walk(interpret(readFile(FIG2_RIL)), {0.0, 0.5 * kPitch, M_PI / 2}, "", 1, 0.0, 0.3);
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  expectAtFacade(run, 3 * kPitch, 0.5 * kPitch, -M_PI / 2);
  EXPECT_EQ(joined(run.log).find("taken as reached"), std::string::npos) << joined(run.log);
}

// The lines of a follower's log but its notes of having resumed.
std::vector<std::string> withoutResumes(const std::vector<std::string>& log) {
  std::vector<std::string> out;
  for (const std::string& line : log)
    if (line.rfind("resumed ", 0) != 0) out.push_back(line);
  return out;
}

TEST(RouteFollower, AFollowerMadeAnewResumesWhereTheLastStopped) {
  // A follower replaced at every frame by one resumed from its progress decides as the one never
  // replaced, to the last bit: Fig. 2 with the crossroads anchored off and the turns ending
  // short (resends, measured blocks, the street line re-centred), the station never recognised
  // (the fallback), a crossing, and experiment 1.
  struct Case {
    std::string route, hidden;
    ril_common::Pose2 start;
    double crossroads_bias, turn_short;
  };
  const ril_common::Pose2 townhall{0.0, 0.5 * kPitch, M_PI / 2};
  const std::vector<Case> cases = {
      {readFile(FIG2_RIL), "", townhall, 0.35, 0.3},
      {readFile(FIG2_RIL), "RailwayStation", townhall, 0.0, 0.0},
      {"$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$CROSS(CrossRoads)\n$BE(AT, CrossRoads)\n$TURN(RIGHT)\n"
       "$STOP(LEFT, Saturn)\n", "", townhall, 0.35, 0.0},
      {readFile(EXPERIMENT1_RIL), "", {3 * kPitch, 0.5 * kPitch, M_PI / 2}, 0.0, 0.3}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.route.substr(0, 60) + " hidden '" + c.hidden + "'");
    const auto route = interpret(c.route);
    const Walk once = walk(route, c.start, c.hidden, 1, c.crossroads_bias, c.turn_short);
    const Walk resumed = walk(route, c.start, c.hidden, 1, c.crossroads_bias, c.turn_short, 3.5, 1);
    ASSERT_TRUE(once.success) << once.reason << "\n" << joined(once.log);
    EXPECT_EQ(resumed.reason, once.reason);
    EXPECT_EQ(withoutResumes(resumed.log), once.log);
    EXPECT_GT(resumed.log.size(), once.log.size()) << "no resume noted";
    EXPECT_EQ(resumed.end.x, once.end.x);
    EXPECT_EQ(resumed.end.y, once.end.y);
    EXPECT_EQ(resumed.end.yaw, once.end.yaw);
    ASSERT_EQ(resumed.views.size(), once.views.size());
    for (size_t i = 0; i < once.views.size(); ++i) EXPECT_EQ(resumed.views[i].text(), once.views[i].text());
  }
}

TEST(RouteFollower, ProgressOfAnotherRouteOrMalformedIsRefusedAndChangesNothing) {
  RouteFollower fig2(interpret(readFile(FIG2_RIL)));
  RouteFollower other(interpret(readFile(EXPERIMENT1_RIL)));
  FollowerInput in;
  in.robot = {0, 0, M_PI / 2};
  fig2.update(in);
  const std::string before = other.saveProgress();
  const auto refused = [&](const std::string& progress, const std::string& says) {
    try {
      other.resume(progress);
      ADD_FAILURE() << "accepted: " << progress.substr(0, 80);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
    EXPECT_EQ(other.saveProgress(), before);
  };
  refused(fig2.saveProgress(), "another route");
  refused("{\"plan\": [", "not JSON");
  refused("[1, 2]", "not a JSON object");
  std::string wrong = before;
  wrong.replace(wrong.find("\"current\":0"), 11, "\"current\":\"x\"");
  refused(wrong, "'current'");
  std::string past = before;
  past.replace(past.find("\"current\":0"), 11, "\"current\":99");
  refused(past, "'current' is past");
}

TEST(RouteFollower, Experiment1EndsAtMcDonalds) {
  // CITY.md: start on x=3 between I(3,0) and I(3,1), heading north; McDonald's on the left
  // of street x=2 between I(2,2) and I(2,3).
  const Walk run = walk(interpret(readFile(EXPERIMENT1_RIL)), {3 * kPitch, 0.5 * kPitch, M_PI / 2});
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  expectAtFacade(run, 2 * kPitch, 2.5 * kPitch, M_PI / 2);
}

TEST(RouteFollower, TakesTheSecondRight) {
  const Walk run = walk(interpret("$START(LEFT, TownHall)\n$TURN(2, RIGHT)\n$GO(FORWARD)\n$STOP(LEFT, Saturn)\n"),
                       {0.0, 0.5 * kPitch, M_PI / 2});
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  // Street y=2 (world y = 4), heading east, Saturn's facade at x = 1.
  EXPECT_NEAR(run.end.y, 2 * kPitch, 0.15);
  EXPECT_LE(std::abs(run.end.x - 0.5 * kPitch), 0.25 * kPitch);
  EXPECT_NEAR(run.end.yaw, 0.0, 0.25);
}

TEST(RouteFollower, TakesTheSecondRightAndWalksOnToTheDestination) {
  // "$GO(2, RIGHT)" (walk to the second crossroads with a right branch, turn, walk on) and then
  // "$GO(FORWARD) $STOP(LEFT, Saturn)": the walk on is the walk to Saturn, not to the next
  // crossroads.
  const std::vector<RouteAction> route = interpret(readFile(TOWNHALL_TO_SATURN_RIL));
  const std::vector<std::string> expected = {"segment 2: walk to crossroads #2", "segment 2: turn right",
                                             "segment 3: walk until Saturn on the LEFT (destination)"};
  EXPECT_EQ(RouteFollower(route).plan(), expected);
  const Walk run = walk(route, {0.0, 0.5 * kPitch, M_PI / 2}, "", 1, 0.35);
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  EXPECT_NEAR(run.end.y, 2 * kPitch, 0.15);
  EXPECT_LE(std::abs(run.end.x - 0.5 * kPitch), 0.25 * kPitch);
}

TEST(RouteFollower, UnrecognisedDestinationFallsBackOnTheBlock) {
  // Turned right at I(3,1), the station never recognised: it was in the first block, which the
  // robot never had in view; the robot walks on to the end of x=3 (I(3,0)) and back.
  const Walk run = walk(interpret(readFile(FIG2_RIL)), {0.0, 0.5 * kPitch, M_PI / 2}, "RailwayStation");
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  expectAtFacade(run, 3 * kPitch, 0.5 * kPitch, -M_PI / 2);
  EXPECT_NE(joined(run.log).find("RailwayStation not recognised"), std::string::npos) << joined(run.log);
}

TEST(RouteFollower, AnUnrecognisedLandmarkOnTheWayFallsBackOnTheCrossroadsCount) {
  const Walk run = walk(interpret(readFile(FIG2_RIL)), {0.0, 0.5 * kPitch, M_PI / 2}, "BurgerKing");
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  expectAtFacade(run, 3 * kPitch, 0.5 * kPitch, -M_PI / 2);
  EXPECT_NE(joined(run.log).find("BurgerKing not recognised, falling back on the route's topology (the crossroads count)"),
            std::string::npos)
      << joined(run.log);
}

TEST(RouteFollower, AViewOnTheWrongSideIsNotConfirmed) {
  // KarStadt is on the right of street y=1 going east; the route says left.
  const Walk run = walk(interpret("$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$TURN(RIGHT)\n$GO(FORWARD)\n"
                                 "$PASS(KarStadt, LEFT)\n$STOP(LEFT, Lidl)\n"),
                       {0.0, 0.5 * kPitch, M_PI / 2});
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  bool found = false;
  for (const ViewOutcome& v : run.views)
    if (v.name == "KarStadt") {
      found = true;
      EXPECT_FALSE(v.confirmed) << v.text();
    }
  EXPECT_TRUE(found);
  // Lidl: the north side of street y=1 between I(0,1) and I(1,1), on the left going east.
  EXPECT_NEAR(run.end.y, kPitch, 0.15);
  EXPECT_LE(std::abs(run.end.x - 0.5 * kPitch), 0.25 * kPitch);
  EXPECT_NEAR(run.end.yaw, 0.0, 0.25);
}

TEST(RouteFollower, APassBetweenTwoLandmarksExpectsBoth) {
  // "$PASS(BETWEEN, KarStadt, AND, Lidl)": the robot walks between them (docs/ril.md), so both
  // are expected, on no side named; on y=1 going east both are in view.
  const std::vector<RouteAction> route = interpret("$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$TURN(RIGHT)\n"
                                                   "$GO(FORWARD)\n$PASS(BETWEEN, KarStadt, AND, Lidl)\n$STOP(AT, CrossRoads)\n");
  EXPECT_EQ(RouteFollower(route).plan()[2], "segment 3: walk to crossroads #1 (destination); expect KarStadt; expect Lidl");
  const Walk run = walk(route, {0.0, 0.5 * kPitch, M_PI / 2});
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  int confirmed = 0;
  for (const ViewOutcome& v : run.views) confirmed += (v.name == "KarStadt" || v.name == "Lidl") && v.confirmed;
  EXPECT_EQ(confirmed, 2) << joined(run.log);
}

TEST(RouteFollower, GoRightAtTheCrossroadsTurnsIntoThatStreet) {
  // "$GO(RIGHT)" (LOC(d, RIGHT)) at the crossroads the robot walked to: turn into the street on
  // the right there and walk on along it (docs/ril.md), to the Karstadt on the right of y=1.
  const std::vector<RouteAction> route =
      interpret("$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$GO(RIGHT)\n$STOP(RIGHT, KarStadt)\n");
  const std::vector<std::string> expected = {"segment 2: walk to crossroads #1", "segment 3: turn right",
                                             "segment 3: walk until KarStadt on the RIGHT (destination)"};
  EXPECT_EQ(RouteFollower(route).plan(), expected);
  const Walk run = walk(route, {0.0, 0.5 * kPitch, M_PI / 2});
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  EXPECT_NEAR(run.end.y, kPitch, 0.15);
  EXPECT_LE(std::abs(run.end.x - 0.5 * kPitch), 0.25 * kPitch);
  EXPECT_NEAR(run.end.yaw, 0.0, 0.25);
}

TEST(RouteFollower, GoLeftMidBlockTurnsAtTheNextCrossroads) {
  // Mid-block, "$GO(LEFT)" is the left at the next crossroads: walk there, turn, walk on. From
  // the Burger King on y=1 heading west: west to I(1,1), left (south) on x=1, on to I(1,0).
  const std::vector<RouteAction> route =
      interpret("$START(LEFT, BurgerKing)\n$GO(LEFT)\n$GO(FORWARD, CrossRoads)\n$STOP(AT, CrossRoads)\n");
  const std::vector<std::string> expected = {"segment 2: walk to crossroads #1", "segment 2: turn left",
                                             "segment 3: walk to crossroads #1 (destination)"};
  EXPECT_EQ(RouteFollower(route).plan(), expected);
  const Walk run = walk(route, {1.5 * kPitch, kPitch, M_PI});
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  EXPECT_NEAR(run.end.x, kPitch, 0.15);
  EXPECT_NEAR(run.end.y, 0.0, 0.15);
  EXPECT_NEAR(ril_common::wrapAngle(run.end.yaw + M_PI / 2), 0.0, 0.25);
}

TEST(RouteFollower, ACrossingIsAWalkOnToWhereItsSegmentSaysItEnds) {
  // "$CROSS(CrossRoads)" at the crossroads the robot walked to crosses that one, and the walk
  // goes on beyond it: "$BE(AT, CrossRoads)" is the next crossroads, where it turns.
  const std::vector<RouteAction> route = interpret(
      "$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$CROSS(CrossRoads)\n$BE(AT, CrossRoads)\n$TURN(RIGHT)\n"
      "$STOP(LEFT, Saturn)\n");
  const std::vector<std::string> expected = {"segment 2: walk to crossroads #1", "segment 3: walk across the crossroads",
                                             "segment 3: walk to crossroads #1", "segment 3: turn right",
                                             "segment 3: walk until Saturn on the LEFT (destination)"};
  EXPECT_EQ(RouteFollower(route).plan(), expected);
  const Walk run = walk(route, {0.0, 0.5 * kPitch, M_PI / 2});
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  EXPECT_NEAR(run.end.y, 2 * kPitch, 0.15);  // street y=2, Saturn's facade at x = 1
  EXPECT_LE(std::abs(run.end.x - 0.5 * kPitch), 0.25 * kPitch);
  EXPECT_NEAR(run.end.yaw, 0.0, 0.25);
  // Mid-block, the same crossing is of the next crossroads; a PASS after it is on the walk on.
  const std::vector<RouteAction> mid = interpret(
      "$START(LEFT, TownHall)\n$CROSS(CrossRoads)\n$PASS(Building, LEFT)\n$BE(AT, CrossRoads)\n$STOP(AT, CrossRoads)\n");
  const std::vector<std::string> mid_plan = {"segment 2: walk across the crossroads",
                                             "segment 2: walk to crossroads #1 (destination); expect Building LEFT"};
  EXPECT_EQ(RouteFollower(mid).plan(), mid_plan);
  const Walk on = walk(mid, {0.0, 0.5 * kPitch, M_PI / 2});
  ASSERT_TRUE(on.success) << on.reason << "\n" << joined(on.log);
  EXPECT_NEAR(on.end.x, 0.0, 0.15);
  EXPECT_NEAR(on.end.y, 2 * kPitch, 0.15);
}

TEST(RouteFollower, AnEndLandmarkBlocksAheadIsWalkedTo) {
  // From the Karstadt (mid-block on y=1, heading east) to the Parking two blocks on, not in
  // view from the start: the robot walks on over the crossroads until it sees it, not to the
  // middle of the block it starts in.
  const Walk run = walk(interpret("$START(RIGHT, KarStadt)\n$GO(TO, Parking)\n$STOP(LEFT, Parking)\n"),
                        {0.5 * kPitch, kPitch, 0.0});
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  EXPECT_NEAR(run.end.y, kPitch, 0.15);
  EXPECT_LE(std::abs(run.end.x - 2.5 * kPitch), 0.25 * kPitch) << joined(run.log);
  EXPECT_EQ(joined(run.log).find("not recognised"), std::string::npos) << joined(run.log);
}

TEST(RouteFollower, AnEndLandmarkInTheNextBlockIsNotTakenForTheFirstBlocksMiddle) {
  // Turned right at I(0,1) into y=1, the Burger King in the second block on the right, seen
  // from 1.9 m only: unseen at the first block's middle, in view once the robot walks past it.
  const Walk run = walk(interpret("$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$TURN(RIGHT)\n$GO()\n"
                                  "$STOP(RIGHT, BurgerKing)\n"),
                        {0.0, 0.5 * kPitch, M_PI / 2}, "", 1, 0, 0, 1.9);
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  EXPECT_NEAR(run.end.y, kPitch, 0.15);
  EXPECT_LE(std::abs(run.end.x - 1.5 * kPitch), 0.25 * kPitch) << joined(run.log);
}

TEST(RouteFollower, AnEndLandmarkBeyondTheCamerasReachAfterATurnIsWalkedTo) {
  // Turned right at I(0,1) into y=1, the Parking three blocks on, seen from 1.9 m only: unseen
  // in the first block (nor in the second), it lies further on, not in the first block.
  const Walk run = walk(interpret("$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$TURN(RIGHT)\n$GO()\n"
                                  "$STOP(LEFT, Parking)\n"),
                        {0.0, 0.5 * kPitch, M_PI / 2}, "", 1, 0, 0, 1.9);
  ASSERT_TRUE(run.success) << run.reason << "\n" << joined(run.log);
  EXPECT_NEAR(run.end.y, kPitch, 0.15);
  EXPECT_LE(std::abs(run.end.x - 2.5 * kPitch), 0.25 * kPitch) << joined(run.log);
  EXPECT_EQ(joined(run.log).find("not recognised"), std::string::npos) << joined(run.log);
}

TEST(RouteFollower, AnUnrecognisedEndLandmarkOfAStreetWalkedStraightOnIsNotGuessed) {
  // From the Karstadt heading east the robot had every block of y=1 in view: a Parking never
  // recognised is in none of them it can tell, and the walk stops lost, not in some block.
  const Walk run = walk(interpret("$START(RIGHT, KarStadt)\n$GO(TO, Parking)\n$STOP(LEFT, Parking)\n"),
                        {0.5 * kPitch, kPitch, 0.0}, "Parking");
  ASSERT_TRUE(run.finished);
  EXPECT_FALSE(run.success) << joined(run.log);
  EXPECT_NE(run.reason.find("lost"), std::string::npos) << run.reason;
}

TEST(RouteFollower, KeepsToTheMiddleOfTheStreet) {
  // The robot stands 0.3 m right of the middle of a street along x whose building fronts
  // (the obstacle grid) stand 0.55 m either side of y = 0.3.
  ril_common::OccupancyGrid grid(600, 200, 0.02, -1.0, -1.8);
  for (int iy = 0; iy < grid.height; ++iy)
    for (int ix = 0; ix < grid.width; ++ix)
      if (std::abs(grid.cellCentreY(iy) - 0.3) >= 0.55) grid.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
  const auto goal = [&](const ril_common::OccupancyGrid* obstacles, std::vector<SeenLandmark> landmarks) {
    RouteFollower follower(interpret("$GO(FORWARD, CrossRoads)\n"));
    FollowerInput in;
    in.obstacles = obstacles;
    in.landmarks = landmarks;
    const FollowerOutput out = follower.update(in);
    EXPECT_TRUE(out.goal);
    return out.goal.value_or(ril_common::Pose2{1e9, 1e9, 0});
  };
  // No crossroads in sight: the walking goal 1 m ahead, between the fronts.
  EXPECT_NEAR(goal(&grid, {}).x, 1.0, 1e-9);
  EXPECT_NEAR(goal(&grid, {}).y, 0.3, 0.03);
  // A crossroads anchored 2.5 m ahead: the goal is there, across it (its anchor is better
  // sideways than the fronts' middle, which a barrier on one half of the street would move).
  EXPECT_NEAR(goal(&grid, {{7, "", "CrossRoads", false, 2.5, 0.22, 0.9}}).x, 2.5, 1e-9);
  EXPECT_NEAR(goal(&grid, {{7, "", "CrossRoads", false, 2.5, 0.22, 0.9}}).y, 0.22, 1e-9);
  // One beyond ~crossroads_range: the fronts again.
  EXPECT_NEAR(goal(&grid, {{7, "", "CrossRoads", false, 3.5, 0.22, 0.9}}).y, 0.3, 0.03);
  // Nothing seen: the line it started on.
  EXPECT_NEAR(goal(nullptr, {}).y, 0.0, 1e-9);
}

TEST(RouteFollower, KeepsBetweenTheKerbLines) {
  // Kerb lines 4 cm wide 0.38 m either side of y = `middle` (the ground markings grid) along a
  // street along x, turned by `tilt` (rad) about the robot; building fronts (the obstacle grid)
  // either side of y = 0, where a barrier on one half of the street would put them.
  const auto markings = [](double middle, double tilt, bool both, double stretch_length) {
    ril_common::OccupancyGrid g(600, 200, 0.02, -1.0, -1.8, ril_common::OccupancyGrid::kFree);
    for (int iy = 0; iy < g.height; ++iy)
      for (int ix = 0; ix < g.width; ++ix) {
        const double x = g.cellCentreX(ix), y = g.cellCentreY(iy) - middle - x * std::tan(tilt);
        const bool kerb = std::abs(std::abs(y) - 0.38) <= 0.02 && (both || y < 0);
        const bool stretch = x > 1.0 && x < 1.0 + stretch_length && std::abs(y - 0.38) <= 0.02;  // of the north kerb
        if (kerb || stretch) g.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
      }
    return g;
  };
  ril_common::OccupancyGrid fronts(600, 200, 0.02, -1.0, -1.8);
  for (int iy = 0; iy < fronts.height; ++iy)
    for (int ix = 0; ix < fronts.width; ++ix)
      if (std::abs(fronts.cellCentreY(iy)) >= 0.55) fronts.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
  const auto goal = [&](const ril_common::OccupancyGrid& kerbs, std::vector<SeenLandmark> landmarks) {
    RouteFollower follower(interpret("$GO(FORWARD, CrossRoads)\n"));
    FollowerInput in;
    in.obstacles = &fronts;
    in.markings = &kerbs;
    in.landmarks = landmarks;
    const FollowerOutput out = follower.update(in);
    EXPECT_TRUE(out.goal);
    return out.goal.value_or(ril_common::Pose2{1e9, 1e9, 0});
  };
  const SeenLandmark crossroads{7, "", "CrossRoads", false, 2.5, 0.12, 0.9};
  // Between the kerbs, not the fronts' middle nor the crossroads anchor.
  EXPECT_NEAR(goal(markings(0.2, 0, true, 0), {}).y, 0.2, 0.02);
  EXPECT_NEAR(goal(markings(0.2, 0, true, 0), {crossroads}).y, 0.2, 0.02);
  // A street 1.5 degrees off the line: its middle over the stretch ahead (0.3-1.7 m).
  EXPECT_NEAR(goal(markings(0.2, 0.026, true, 0), {}).y, 0.2 + 1.0 * std::tan(0.026), 0.03);
  // Kerbs whose middle lies farther off the line than ~kerb_max_shift: not taken.
  EXPECT_NEAR(goal(markings(0.35, 0, true, 0), {crossroads}).y, 0.12, 1e-9);
  // One kerb only: the crossroads ahead, else the fronts.
  EXPECT_NEAR(goal(markings(0.2, 0, false, 0), {crossroads}).y, 0.12, 1e-9);
  EXPECT_NEAR(goal(markings(0.2, 0, false, 0), {}).y, 0.0, 0.03);
  // The other seen along 0.16 m only (less than ~kerb_min_length): not a kerb; along 0.6 m: one.
  EXPECT_NEAR(goal(markings(0.2, 0, false, 0.16), {crossroads}).y, 0.12, 1e-9);
  EXPECT_NEAR(goal(markings(0.2, 0, false, 0.6), {crossroads}).y, 0.2, 0.03);  // to a cell
}

// The robot's heading estimate drifted by 3 degrees: the street's kerbs lie turned by that from
// the street line it started on. Frame after frame the line turns onto them (a quarter of the
// angle measured each time), and stays between them.
TEST(RouteFollower, TurnsTheStreetLineOntoTheKerbs) {
  const double tilt = 3 * M_PI / 180;
  ril_common::OccupancyGrid kerbs(600, 200, 0.02, -1.0, -1.8, ril_common::OccupancyGrid::kFree);
  for (int iy = 0; iy < kerbs.height; ++iy)
    for (int ix = 0; ix < kerbs.width; ++ix) {
      const double x = kerbs.cellCentreX(ix), y = kerbs.cellCentreY(iy) - x * std::tan(tilt);
      if (std::abs(std::abs(y) - 0.38) <= 0.02) kerbs.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
    }
  const auto heading_after = [&](int frames, FollowerOptions options) {
    RouteFollower follower(interpret("$GO(FORWARD, CrossRoads)\n"), options);
    FollowerInput in;
    in.markings = &kerbs;
    for (int k = 0; k < frames; ++k) {
      in.time = 0.1 * k;
      follower.update(in);
    }
    return follower.streetHeading();
  };
  // The first frame: towards the kerbs by part of the angle (a quarter of it, less what the
  // kerbs' bins, a few cells either side, cut off a line this far off).
  EXPECT_GT(heading_after(1, {}), 0.1 * tilt);
  EXPECT_LT(heading_after(1, {}), 0.26 * tilt);
  EXPECT_NEAR(heading_after(30, {}), tilt, 0.3 * M_PI / 180);
  FollowerOptions off;
  off.kerb_align_gain = 0;
  EXPECT_EQ(heading_after(30, off), 0.0);
  // Too little of them in sight (kerb_fit_span): not turned.
  FollowerOptions short_sight;
  short_sight.kerb_fit_span = 1.5;
  EXPECT_EQ(heading_after(30, short_sight), 0.0);
}

TEST(RouteFollower, WalkingGoalsStepAsideFromWhatTheGridShows) {
  // A box on the middle of the street 1 m ahead (y -0.15..0.1): the walking goal there moves
  // to the nearest side with 0.2 m free around it, the left (the box reaches less far left).
  ril_common::OccupancyGrid grid(300, 200, 0.02, -1.0, -2.0);
  for (int iy = 0; iy < grid.height; ++iy)
    for (int ix = 0; ix < grid.width; ++ix) {
      const double x = grid.cellCentreX(ix), y = grid.cellCentreY(iy);
      if (x > 0.8 && x < 1.2 && y > -0.15 && y < 0.1) grid.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
    }
  RouteFollower follower(interpret("$GO(FORWARD, CrossRoads)\n"));
  FollowerInput in;
  in.obstacles = &grid;
  const FollowerOutput out = follower.update(in);
  ASSERT_TRUE(out.goal);
  EXPECT_NEAR(out.goal->x, 1.0, 1e-9);
  EXPECT_NEAR(out.goal->y, 0.3, 0.026);  // the first free one of 0.05 m steps: 0.1 + 0.2 clearance
  EXPECT_NEAR(out.goal->yaw, 0.0, 1e-9);
}

TEST(RouteFollower, ACrossingsEndOnABoxMovesOnPastIt) {
  // A crossroads 1 m ahead: the crossing ends 0.65 m beyond it, on a box (x 1.5..1.8) with no
  // room beside it within the fronts (|y| >= 0.45). The crossing may end anywhere beyond the
  // crossroads: past the box, 0.2 m clear of it. A walk's end at a crossroads does not move on.
  ril_common::OccupancyGrid grid(300, 200, 0.02, -1.0, -2.0);
  for (int iy = 0; iy < grid.height; ++iy)
    for (int ix = 0; ix < grid.width; ++ix) {
      const double x = grid.cellCentreX(ix), y = grid.cellCentreY(iy);
      if ((x > 1.5 && x < 1.8 && std::abs(y) < 0.1) || std::abs(y) >= 0.45) grid.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
    }
  const auto endGoal = [&](const std::string& route, double crossroads_x) {
    RouteFollower follower(interpret(route));
    FollowerInput in;
    in.obstacles = &grid;
    in.landmarks = {{7, "", "CrossRoads", false, crossroads_x, 0.0, 0.9}};
    return follower.update(in).goal;
  };
  const std::optional<ril_common::Pose2> crossing = endGoal("$CROSS(CrossRoads)\n$BE(AT, CrossRoads)\n", 1.0);
  ASSERT_TRUE(crossing);
  EXPECT_GT(crossing->x, 1.8);
  EXPECT_LE(crossing->x, 1.8 + 0.2 + 0.05);
  const std::optional<ril_common::Pose2> at_crossroads = endGoal("$GO(FORWARD, CrossRoads)\n", 1.65);
  ASSERT_TRUE(at_crossroads);
  EXPECT_NEAR(at_crossroads->x, 1.65, 1e-9);
}

TEST(RouteFollower, AWalkThatFindsNoCrossroadsStopsLost) {
  // No crossroads is ever seen: the walk to the first one would go on for ever.
  const Walk run = walk(interpret("$GO(FORWARD, CrossRoads)\n$TURN(RIGHT)\n"), {0.0, 0.5 * kPitch, M_PI / 2},
                        "CrossRoads");
  ASSERT_TRUE(run.finished);
  EXPECT_FALSE(run.success);
  EXPECT_NE(run.reason.find("lost"), std::string::npos) << run.reason;
  EXPECT_LT(run.end.y - 0.5 * kPitch, 1.5 * kPitch + 1.5);  // within the limit and a lookahead
}

TEST(RouteFollower, FallingEndsTheRoute) {
  RouteFollower follower(interpret(readFile(FIG2_RIL)));
  FollowerInput in;
  in.fallen = true;
  const FollowerOutput out = follower.update(in);
  EXPECT_TRUE(out.finished);
  EXPECT_FALSE(out.success);
  EXPECT_NE(out.reason.find("fallen"), std::string::npos);
}

TEST(RouteFollower, ABlockedStreetStopsTheRouteWithItsReason) {
  RouteFollower follower(interpret(readFile(FIG2_RIL)));
  FollowerInput in;
  FollowerOutput out = follower.update(in);
  ASSERT_TRUE(out.goal);
  for (int k = 0; k < 5 && !out.finished; ++k) {
    in.time += 0.1;
    in.planner_failed = true;
    in.planner_reason = "no stance at the goal is free";
    out = follower.update(in);
  }
  EXPECT_TRUE(out.finished);
  EXPECT_FALSE(out.success);
  EXPECT_NE(out.reason.find("blocked"), std::string::npos) << out.reason;
}

}  // namespace
}  // namespace route_follower
