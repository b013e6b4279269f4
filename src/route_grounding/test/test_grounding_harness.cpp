// The grounding harness itself: its route conversion is the nodes' own (on generated routes,
// against ril_msgs and the nodes' functions); the perception stand-in's geometry (a landmark in
// range and in view is seen, outside the field or behind a building it is not) and its
// percepts anchor as the recogniser's do; arrival is judged by CITY.md's rule; the paper's
// Fig. 2 route, in RIL and in English, arrives from the Fig. 2 start, and so do the routes of
// the route rostests; runs are deterministic.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "route_follower/msg_conversion.h"
#include "landmark_anchoring/msg_conversion.h"
#include "landmark_anchoring/lexicon_models.h"
#include "ril_interpreter/msg_conversion.h"
#include "ril_interpreter/topological_map.h"
#include "route_grounding/grounding_harness.h"
#include "route_grounding/lexicon_names.h"
#include "route_grounding/route_conversion.h"
#include "test_data.h"

namespace route_grounding {
namespace {

namespace la = landmark_anchoring;
namespace ril = ril_interpreter;
using ode_humanoid_sim::WorldModel;

const la::ModelLibrary& models() {
  static const la::ModelLibrary m = la::loadLexiconModels(RIL_LEXICON, ANCHORING_MODELS);
  return m;
}
const GroundingHarness& harness() {
  static const GroundingHarness h(city(), interpreter(), models());
  return h;
}
const std::vector<GeneratedRoute>& routes() {
  static const std::vector<GeneratedRoute> r = RouteGenerator(city(), lexiconGeneratorOptions(RIL_LEXICON)).generate(7, 200);
  return r;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += "  " + l + "\n";
  return s;
}

// ---- the conversion is the nodes' ----

std::string describe(const route_follower::RouteAction& a) {
  std::string s = std::to_string(a.segment) + " " + a.primitive + " " + a.command + " [" + a.script + "]";
  for (const route_follower::RouteRelation& r : a.relations) {
    s += " " + r.relation + "(" + r.region + "," + std::to_string(r.count);
    for (const route_follower::RouteLandmark& l : r.landmarks) s += "," + l.symbol + "=" + l.name + (l.definite ? "!" : "");
    s += ")";
  }
  return s;
}

std::string describe(const la::RouteSymbol& s) {
  return s.id + " " + s.name + " " + la::toString(s.feature_class) + (s.definite ? " definite " : " indefinite ") + s.region +
         " " + s.relation + " " + std::to_string(s.segment) + " " + s.place + " street " + std::to_string(s.street) + (s.at_start ? " at start" : "");
}

template <typename T>
std::vector<std::string> describeAll(const std::vector<T>& items) {
  std::vector<std::string> out;
  for (const T& i : items) out.push_back(describe(i));
  return out;
}

TEST(RouteConversion, IsTheNodesOwnOnGeneratedRoutes) {
  for (const GeneratedRoute& g : routes())
    for (const std::string* text : {&g.ril, &g.english}) {
      const ril::SymbolicRoute route = interpreter().interpret(*text);
      const ril_msgs::SymbolicRoute msg = ril::toMsg(route, interpreter().lexicon());
      const ril_msgs::TopologicalMap map = ril::toMsg(ril::buildTopologicalMap(route, interpreter().lexicon()), route,
                                                      interpreter().lexicon());
      ASSERT_EQ(describeAll(followerRoute(route, interpreter().lexicon())), describeAll(route_follower::routeFromMsg(msg)))
          << *text;
      ASSERT_EQ(describeAll(anchoringRoute(route, interpreter().lexicon()).symbols),
                describeAll(la::routeFromMsgs(msg, &map).symbols))
          << *text;
    }
}

// ---- the perception stand-in ----

// The left camera's optical frame of a robot at (x, y) heading yaw (world).
Eigen::Isometry3d cameraAt(double x, double y, double yaw) {
  const Eigen::Vector3d f(std::cos(yaw), std::sin(yaw), 0), r(std::sin(yaw), -std::cos(yaw), 0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = r;
  t.linear().col(1) = -Eigen::Vector3d::UnitZ();
  t.linear().col(2) = f;
  t.translation() = Eigen::Vector3d(x, y, 0.534);
  return t;
}

const Sighting* sighted(const std::vector<Sighting>& seen, const std::string& name, const Eigen::Vector2d& near = Eigen::Vector2d::Zero(),
                        double within = 1e9) {
  for (const Sighting& s : seen)
    if (s.landmark->name == name && (s.point.head<2>() - near).norm() < within) return &s;
  return nullptr;
}

TEST(PerceptionStandIn, ALandmarkInRangeAndInViewIsSeen) {
  // On street y=1 west of I(0,1), heading east: the Karstadt logo 1.6 m ahead, 20 deg right.
  const std::vector<Sighting> seen = harness().perception().inView(cameraAt(-0.5, 2.0, 0.0));
  const Sighting* k = sighted(seen, "KarStadt");
  ASSERT_TRUE(k) << "KarStadt not seen";
  EXPECT_NEAR((k->point - city().landmark("KarStadt")->facade_centre).norm(), 0.0, 1e-9);
  EXPECT_LT(k->distance, 2.6);
  // The crossroads I(1,1), 2.5 m ahead (the one the robot is about to enter lies below the field).
  const Sighting* c = sighted(seen, "CrossRoads", {2, 2}, 0.5);
  ASSERT_TRUE(c) << "the crossroads I(1,1) ahead not seen";
  EXPECT_FALSE(c->footprint.empty());
}

TEST(PerceptionStandIn, ALandmarkOutsideTheFieldIsNotSeen) {
  // The same place heading north: the Karstadt logo 70 deg to the right, out of the 60 deg field;
  // heading west, behind the robot.
  EXPECT_FALSE(sighted(harness().perception().inView(cameraAt(-0.5, 2.0, M_PI / 2)), "KarStadt"));
  EXPECT_FALSE(sighted(harness().perception().inView(cameraAt(-0.5, 2.0, M_PI)), "KarStadt"));
  // Beyond the range of its class: from I(0,1) heading east the Burger King logo is 3 m away.
  const Eigen::Isometry3d far = cameraAt(0.0, 2.0, 0.0);
  const Eigen::Vector3d bk = far.inverse() * city().landmark("BurgerKing")->facade_centre;
  ASSERT_GT(bk.z(), 0);
  ASSERT_LT(std::abs(std::atan2(bk.x(), bk.z())), M_PI / 6) << "in the field";
  ASSERT_GT(bk.norm(), 2.6);
  EXPECT_FALSE(sighted(harness().perception().inView(far), "BurgerKing"));
}

TEST(PerceptionStandIn, ALandmarkBehindABuildingIsNotSeen) {
  // On street x=0 at mid-block, heading east into block B(0,0): the crossroads I(1,0) lies in the
  // field and within the Color range, but the block's building (the Karstadt) stands between.
  const Eigen::Isometry3d camera = cameraAt(0.0, 1.0, 0.0);
  const Eigen::Vector3d c = camera.inverse() * Eigen::Vector3d(2.0, 0.0, 0.0);
  ASSERT_GT(c.z(), 0);
  ASSERT_LT(std::abs(c.x()), c.z() * std::tan(M_PI / 6));
  ASSERT_LT(std::abs(c.y()), c.z() * std::tan(M_PI / 8));
  ASSERT_LT(c.norm(), 4.0);
  const std::vector<Sighting> seen = harness().perception().inView(camera);
  EXPECT_FALSE(sighted(seen, "CrossRoads", {2.0, 0.0}, 0.5)) << "seen through the building";
}

TEST(PerceptionStandIn, PerceptsAnchorAsTheRecognisersDo) {
  // Two frames 0.1 m apart: each landmark is one anchor, tracked, confident, in odom.
  const Eigen::Isometry3d odom_from_world = Eigen::Isometry3d::Identity();
  std::mt19937 rng(3);
  la::AnchorManager anchors;
  for (int k = 0; k < 2; ++k) {
    la::StereoFrame frame;
    frame.time = 0.1 * k;
    frame.left_in_odom = cameraAt(-0.6 + 0.1 * k, 2.0, 0.0);
    const std::vector<la::Percept> percepts = harness().perception().perceive(frame.left_in_odom, odom_from_world, rng);
    ASSERT_FALSE(percepts.empty());
    for (const la::Percept& p : percepts) {
      EXPECT_TRUE(p.localised);
      EXPECT_GE(p.confidence, 0.5) << p.name;
      EXPECT_LT(p.distance, 5.1);
    }
    anchors.update(percepts, frame);
  }
  const std::vector<const la::Anchor*> karstadt = anchors.named("KarStadt");
  ASSERT_EQ(karstadt.size(), 1u);
  EXPECT_EQ(karstadt[0]->observations, 2);
  EXPECT_LT((karstadt[0]->position - city().landmark("KarStadt")->facade_centre).norm(), 0.05);
  int crossroads_anchors = 0;
  for (const la::Anchor& a : anchors.anchors()) crossroads_anchors += a.name == "CrossRoads";
  EXPECT_EQ(crossroads_anchors, 1) << "one anchor per crossroads in view";
}

TEST(PerceptionStandIn, TheSameSeedGivesTheSamePercepts) {
  const auto positions = [](uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<double> out;
    for (const la::Percept& p : harness().perception().perceive(cameraAt(0.0, 1.5, M_PI / 2), Eigen::Isometry3d::Identity(), rng))
      out.push_back(p.position.x() + p.position.y());
    return out;
  };
  EXPECT_EQ(positions(5), positions(5));
  EXPECT_NE(positions(5), positions(6));
}

// ---- the judge and the pipeline ----

// Fig. 2's destination (CITY.md): street x=3 from I(3,1) to I(3,0), at the station's facade,
// heading south, the station on the left.
Destination fig2Destination() {
  Destination d;
  d.segment = {Eigen::Vector2i(3, 1), Eigen::Vector2i(3, 0)};
  d.along = city().pitch() - city().landmark("RailwayStation")->facade_centre.y();  // from I(3,1)
  d.point = Eigen::Vector2d(3 * city().pitch(), city().landmark("RailwayStation")->facade_centre.y());
  d.tolerance = 0.25 * city().pitch();
  d.heading = -M_PI / 2;
  d.landmark = "RailwayStation";
  d.side = "LEFT";
  return d;
}
const Pose2D kFig2Start{0.0, 1.0, M_PI / 2};  // street x=0 between I(0,0) and I(0,1), heading north

TEST(JudgeArrival, FollowsCityMdsRule) {
  const Destination d = fig2Destination();
  const double p = city().pitch(), w = city().streetWidth();
  EXPECT_TRUE(judgeArrival(d, {d.point.x(), d.point.y() + 0.4, -M_PI / 2}, p, w).arrived);
  EXPECT_FALSE(judgeArrival(d, {d.point.x(), d.point.y() + 0.6, -M_PI / 2}, p, w).arrived) << "beyond the tolerance";
  EXPECT_FALSE(judgeArrival(d, {d.point.x() + 0.5, d.point.y(), -M_PI / 2}, p, w).arrived) << "off the street";
  EXPECT_FALSE(judgeArrival(d, {d.point.x(), d.point.y(), M_PI / 2}, p, w).arrived) << "the station on the right";
}

TEST(GroundingHarness, Fig2ArrivesInRilAndInEnglish) {
  for (const char* file : {FIG2_RIL, FIG2_EN}) {
    const RunOutcome o = harness().run(readFile(file), kFig2Start, fig2Destination(), 1);
    EXPECT_TRUE(o.arrived) << file << ": " << o.failure << "\n" << joined(o.log);
    EXPECT_TRUE(o.follower_success);
    EXPECT_LT(o.frames, 600);
  }
}

TEST(GroundingHarness, Fig2ArrivesWalking) {
  HarnessOptions options;
  options.walk_step = 0.3;
  const GroundingHarness walking(city(), interpreter(), models(), options);
  const RunOutcome o = walking.run(readFile(FIG2_RIL), kFig2Start, fig2Destination(), 1);
  EXPECT_TRUE(o.arrived) << o.failure << "\n" << joined(o.log);
  // 8 m of streets at 0.3 m a frame: more frames than the teleport's, each goal walked to.
  EXPECT_GT(o.frames, 27);
  EXPECT_GT(o.frames, harness().run(readFile(FIG2_RIL), kFig2Start, fig2Destination(), 1).frames);
}

// The destination of a route test's metadata (tests/data/routes/README.md): the street segment
// between two crossroads "I(i,j)", at the landmark's facade, on the side it names.
Destination destinationOf(const YAML::Node& d) {
  const auto node = [](const std::string& s) {
    int i = 0, j = 0;
    std::sscanf(s.c_str(), "I(%d,%d)", &i, &j);
    return Eigen::Vector2i(i, j);
  };
  Destination out;
  out.segment = {node(d["between"][0].as<std::string>()), node(d["between"][1].as<std::string>())};
  const Eigen::Vector2d from = out.segment.from.cast<double>() * city().pitch();
  const Eigen::Vector2d u = (out.segment.to - out.segment.from).cast<double>().normalized();
  out.landmark = d["landmark"].as<std::string>();
  out.along = (city().landmark(out.landmark)->facade_centre.head<2>() - from).dot(u);
  out.point = from + out.along * u;
  out.tolerance = 0.25 * city().pitch();
  out.heading = std::atan2(u.y(), u.x());
  for (const char c : d["side"].as<std::string>()) out.side += char(std::toupper(c));
  return out;
}

TEST(GroundingHarness, TheRouteTestsRoutesArrive) {
  // The routes of tests/route_*.test (their metadata: start, destination), in RIL and in
  // English, teleported and walking: what the whole stack walks there, grounded here.
  HarnessOptions options;
  options.walk_step = 0.3;
  const GroundingHarness walking(city(), interpreter(), models(), options);
  int runs = 0;
  for (const char* name : {"fig2_townhall_to_railway", "experiment1_station_to_mcdonalds", "townhall_to_saturn",
                           "saturn_to_mcdonalds", "mcdonalds_to_station", "lidl_around_to_saturn", "station_to_lidl",
                           "faulty/one_wrong_instruction"}) {
    const YAML::Node meta = YAML::LoadFile(std::string(ROUTE_TESTS_DIR) + "/" + name + ".yaml");
    const Pose2D start{meta["start"]["x"].as<double>(), meta["start"]["y"].as<double>(), meta["start"]["yaw"].as<double>()};
    for (const char* text : {"route", "english"}) {
      if (!meta[text]) continue;
      const std::string route = readFile(std::string(REPO_ROOT) + "/" + meta[text].as<std::string>());
      for (const GroundingHarness* h : {&harness(), &walking}) {
        const RunOutcome o = h->run(route, start, destinationOf(meta["destination"]), 1);
        EXPECT_TRUE(o.arrived) << name << " (" << text << (h == &walking ? ", walking" : ", teleport") << "): " << o.failure
                               << "\n" << joined(o.log);
        ++runs;
      }
    }
  }
  EXPECT_EQ(runs, 30);
}

TEST(GroundingHarness, ARefusedRouteSaysWhy) {
  const RunOutcome o = harness().run("$TURN()\n$TURN()\n", kFig2Start, fig2Destination(), 1);
  EXPECT_FALSE(o.executable);
  EXPECT_FALSE(o.arrived);
  EXPECT_NE(o.failure.find("refused"), std::string::npos) << o.failure;
}

TEST(GroundingHarness, RunsAreDeterministicAndReported) {
  int arrived = 0;
  for (size_t i = 0; i < 40; ++i) {
    const RunOutcome a = harness().run(routes()[i]), b = harness().run(routes()[i]);
    EXPECT_EQ(a.arrived, b.arrived);
    EXPECT_EQ(a.failure, b.failure);
    EXPECT_EQ(a.log, b.log);
    EXPECT_EQ(a.arrived, a.failure.empty());
    arrived += a.arrived;
  }
  // The arrival itself is grounding_arrival_test's bar.
  std::cout << arrived << " of 40 generated routes arrived\n";
}

TEST(Conversion, AnchorsReachTheFollowerAsThroughTheNodes) {
  la::AnchorManager anchors;
  std::mt19937 rng(1);
  la::StereoFrame frame;
  frame.left_in_odom = cameraAt(-0.5, 2.0, 0.0);
  anchors.update(harness().perception().perceive(frame.left_in_odom, Eigen::Isometry3d::Identity(), rng), frame);
  ril_msgs::Anchors msg;
  for (const la::Anchor& a : anchors.anchors()) msg.anchors.push_back(la::toMsg(a, anchors, "anchor_"));
  const auto describe = [](const std::vector<route_follower::SeenLandmark>& ls) {
    std::vector<std::string> out;
    for (const auto& l : ls)
      out.push_back(std::to_string(l.id) + l.symbol + l.name + std::to_string(l.definite) + std::to_string(l.x) +
                    std::to_string(l.y) + std::to_string(l.confidence));
    return out;
  };
  ASSERT_FALSE(msg.anchors.empty());
  EXPECT_EQ(describe(followerLandmarks(anchors)), describe(route_follower::landmarksFromMsg(msg)));
}

}  // namespace
}  // namespace route_grounding
