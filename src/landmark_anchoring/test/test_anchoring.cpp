// Anchoring: lifecycle on walks through the rendered city (found, tracked, lost, reacquired:
// the same anchor), ambiguity resolved with the route's relations (two Buildings in view, the
// route says LEFT; the crossroads count along a street with one patch occluded), a definite
// landmark seen in two places, a definite landmark not recognised, the side query.
#include <gtest/gtest.h>

#include <cmath>

#include "city_views.h"
#include "landmark_anchoring/anchoring.h"
#include "landmark_anchoring/lexicon_models.h"
#include "landmark_anchoring/recognition.h"

namespace landmark_anchoring {
namespace {

using namespace landmark_anchoring::testing;

const ModelLibrary& library() {
  static const ModelLibrary lib = loadLexiconModels(RIL_LEXICON, ANCHORING_MODELS);
  return lib;
}

// Walks: a camera pose per frame, 10 frames a second.
struct Walker {
  explicit Walker(const sim::Scene& scene = city().scene(), RecognizerOptions options = {})
      : camera(320, 240, scene), rec(library(), options) {}
  void step(const Eigen::Isometry3d& pose) {
    const StereoFrame f = camera.shoot(pose, t);
    last = rec.recognise(f);
    anchors.update(last, f);
    for (const AnchorReport& r : anchors.reports()) log.push_back(r);
    t += 0.1;
  }
  CityCamera camera;
  Recognizer rec;
  AnchorManager anchors;
  std::vector<Percept> last;
  std::vector<AnchorReport> log;
  double t = 0;
};

int count(const std::vector<AnchorReport>& log, AnchorReport::Kind k, int anchor) {
  int n = 0;
  for (const AnchorReport& r : log) n += r.kind == k && r.anchor == anchor;
  return n;
}

TEST(Anchoring, WalkPastLoseAndSeeAgainReacquiresTheSameAnchor) {
  const sim::Landmark* karstadt = city().landmark("KarStadt");
  ASSERT_NE(karstadt, nullptr);
  Walker w;
  // East along street y=1, looking 60 degrees to the right at the facades on its south side.
  for (double x = 0.2; x <= 0.8 + 1e-9; x += 0.1) w.step(heading(x, 2.0, -M_PI / 3));
  std::vector<const Anchor*> ks = w.anchors.named("KarStadt");
  ASSERT_EQ(ks.size(), 1u) << "KarStadt anchored while walking past it";
  const int id = ks[0]->id;
  EXPECT_GE(ks[0]->observations, 4);
  EXPECT_EQ(ks[0]->state, AnchorState::kTracked);
  const Knoxel first_signature = ks[0]->signature;
  EXPECT_TRUE(w.anchors.query("KarStadt", "RIGHT").visible) << w.anchors.query("KarStadt", "RIGHT").message;
  EXPECT_FALSE(w.anchors.query("KarStadt", "LEFT").visible);
  // Walk on: KarStadt leaves the view, the anchor is lost after a second.
  for (double x = 0.9; x <= 2.6 + 1e-9; x += 0.1) w.step(heading(x, 2.0, -M_PI / 3));
  ASSERT_NE(w.anchors.find(id), nullptr);
  EXPECT_EQ(w.anchors.find(id)->state, AnchorState::kLost);
  EXPECT_EQ(count(w.log, AnchorReport::kLost, id), 1);
  EXPECT_FALSE(w.anchors.query("KarStadt", "").visible);
  EXPECT_NE(w.anchors.query("KarStadt", "").message.find("not in view"), std::string::npos);
  // BurgerKing came into view meanwhile: another anchor.
  EXPECT_EQ(w.anchors.named("BurgerKing").size(), 1u);
  // Look back at KarStadt from further east: the same anchor again.
  for (int k = 0; k < 3; ++k) w.step(lookAt(Eigen::Vector3d(2.3 - 0.1 * k, 2.0, kEyeHeight), karstadt->facade_centre));
  ks = w.anchors.named("KarStadt");
  ASSERT_EQ(ks.size(), 1u);
  EXPECT_EQ(ks[0]->id, id);
  EXPECT_EQ(count(w.log, AnchorReport::kReacquired, id), 1);
  EXPECT_EQ(ks[0]->times_lost, 1);
  EXPECT_EQ(ks[0]->times_reacquired, 1);
  EXPECT_TRUE(ks[0]->state == AnchorState::kTracked || ks[0]->state == AnchorState::kReacquired);
  // Its pose is the facade's; the signature followed the new sightings.
  EXPECT_LT((ks[0]->position - karstadt->facade_centre).norm(), 0.05);
  EXPECT_NE(ks[0]->signature[kSiftMatches], first_signature[kSiftMatches]);
  EXPECT_GT(ks[0]->confidence, 0.9);
}

TEST(Anchoring, TwoBuildingsInViewTheRouteSaysLeft) {
  // North along street x=3 between I(3,1) and I(3,2): building_2_2 on the left, building_3_2
  // on the right.
  for (const char* side : {"LEFT", "RIGHT"}) {
    Walker w;
    RouteContext route;
    route.symbols.push_back({"LM1", "Building", FeatureClass::kTexture, false, side, "LOC", 1, "P1"});
    w.anchors.setRoute(route);
    for (double y = 2.6; y <= 3.8 + 1e-9; y += 0.1) w.step(lookAt(Eigen::Vector3d(6.0, y, kEyeHeight), {6.0, 6.5, 0.45}));
    const Anchor* a = w.anchors.forSymbol("LM1");
    ASSERT_NE(a, nullptr) << side;
    const std::string want = std::string(side) == "LEFT" ? "building_2_2" : "building_3_2";
    const Eigen::AlignedBox3d box = modelBounds(city(), want);
    EXPECT_LT(box.exteriorDistance(a->position), 0.1) << side << ": LM1 is anchored at " << a->position.transpose();
    EXPECT_GT(a->choice_confidence, 0.5) << side;
    int buildings = 0;
    for (const Anchor* b : w.anchors.named("Building")) buildings += b->state != AnchorState::kLost;
    EXPECT_GE(buildings, 2) << side << ": both buildings anchored";
    if (std::string(side) == "LEFT") {
      // The choice among the candidates is reported, with its confidence.
      bool reported = false;
      for (const AnchorReport& r : w.log)
        if (r.kind == AnchorReport::kChoice && r.symbol == "LM1") {
          reported = true;
          EXPECT_NE(r.text.find("candidates"), std::string::npos) << r.text;
          EXPECT_NE(r.text.find("LEFT"), std::string::npos) << r.text;
          EXPECT_GT(r.confidence, 0.5);
        }
      EXPECT_TRUE(reported);
    }
  }
}

TEST(Anchoring, CrossroadsCountAlongAStreetStaysRightWithAPatchOccluded) {
  // East along street y=1; a low wall stands across the patch of I(2,1) and splits it.
  sim::Scene scene = city().scene();
  sim::SceneBox wall;
  wall.name = "occluder/link/wall";
  wall.pose.translation() = Eigen::Vector3d(4.0, 2.0, 0.1);
  wall.size = Eigen::Vector3d(0.12, 0.9, 0.2);
  wall.color = Eigen::Vector3f(0.2f, 0.2f, 0.22f);
  scene.boxes.push_back(wall);
  Walker w(scene);
  RouteContext route;  // "... the first, second and third crossroads"
  for (int k = 1; k <= 3; ++k)
    route.symbols.push_back({"LM" + std::to_string(k), "CrossRoads", FeatureClass::kColor, false, "AT", "LOC", unsigned(k), ""});
  w.anchors.setRoute(route);
  int split_frames = 0;
  for (double x = 0.3; x <= 5.5 + 1e-9; x += 0.1) {
    w.step(heading(x, 2.0, 0.0, 0.2));
    int at_occluded = 0;
    for (const Percept& p : w.last) at_occluded += p.name == "CrossRoads" && !p.weak && (p.position - Eigen::Vector3d(4, 2, 0)).norm() < 0.6;
    split_frames += at_occluded >= 2;
  }
  EXPECT_GT(split_frames, 0) << "the wall splits the patch into two percepts in some frames";
  // The crossroads along the street walked (others are seen down the cross streets).
  std::vector<const Anchor*> xs;
  for (const Anchor* a : w.anchors.named("CrossRoads"))
    if (std::abs(a->position.y() - 2.0) < 0.5) xs.push_back(a);
  for (const Anchor* a : w.anchors.named("CrossRoads"))
    std::printf("  anchor %d %s at (%.2f, %.2f) seen %d times\n", a->id, a->symbol.c_str(), a->position.x(), a->position.y(),
                a->observations);
  ASSERT_EQ(xs.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d at(2.0 * (k + 1), 2.0, 0.0);
    const Anchor* a = w.anchors.forSymbol("LM" + std::to_string(k + 1));
    ASSERT_NE(a, nullptr) << k;
    EXPECT_LT((a->position - at).norm(), 0.3) << "LM" << k + 1 << " at " << a->position.transpose();
  }
}

// Synthetic percepts for the rules that need no images.
Percept percept(const std::string& name, FeatureClass c, bool definite, const Eigen::Vector3d& at, double conf, bool weak = false) {
  Percept p;
  p.name = name;
  p.feature_class = c;
  p.definite = definite;
  p.localised = true;
  p.position = at;
  p.covariance = 0.0004 * Eigen::Matrix3d::Identity();
  p.confidence = conf;
  p.weak = weak;
  p.knoxel[kHueCorrelation] = 0.9;
  p.knoxel[kSiftMatches] = weak ? 4 : 30;
  p.distance = at.norm();
  return p;
}

StereoFrame still(double t) {  // a camera at the origin looking along +x
  StereoFrame f;
  f.left_in_odom = heading(0, 0, 0);
  f.time = t;
  return f;
}

TEST(Anchoring, AGroundPatchSeenInPartsStandsAtTheCentreOfAllThatWasSeen) {
  // A 0.8 m patch centred at (4, 2): one view shows its near half, a later one its far half.
  const auto square = [](double x0, double x1) {
    return std::vector<Eigen::Vector2d>{{x0, 1.6}, {x1, 1.6}, {x1, 2.4}, {x0, 2.4}};
  };
  Percept near_half = percept("CrossRoads", FeatureClass::kColor, false, {3.8, 2.0, 0.0}, 0.9);
  near_half.footprint = {square(3.6, 4.0)};
  Percept far_half = percept("CrossRoads", FeatureClass::kColor, false, {4.2, 2.0, 0.0}, 0.9);
  far_half.footprint = {square(4.0, 4.4)};
  AnchorManager m;
  m.update({near_half}, still(0.0));
  ASSERT_EQ(m.anchors().size(), 1u);
  EXPECT_LT((m.anchors()[0].position.head<2>() - Eigen::Vector2d(3.8, 2.0)).norm(), 0.03) << "what one view saw";
  m.update({far_half}, still(0.1));
  ASSERT_EQ(m.anchors().size(), 1u) << "both halves are the one patch";
  EXPECT_LT((m.anchors()[0].position.head<2>() - Eigen::Vector2d(4.0, 2.0)).norm(), 0.03) << "the whole patch";
  // Split in one frame by something in front of it: the pieces' union, not their mean.
  Percept left = percept("CrossRoads", FeatureClass::kColor, false, {6.2, 2.2, 0.0}, 0.9);
  left.footprint = {{{5.6, 2.0}, {6.4, 2.0}, {6.4, 2.4}, {5.6, 2.4}}};
  Percept corner = percept("CrossRoads", FeatureClass::kColor, false, {6.3, 1.8, 0.0}, 0.9);
  corner.footprint = {{{6.2, 1.6}, {6.4, 1.6}, {6.4, 2.0}, {6.2, 2.0}}};
  m.update({left, corner}, still(0.2));
  ASSERT_EQ(m.anchors().size(), 2u);
  const Eigen::Vector2d union_centroid = (0.32 * Eigen::Vector2d(6.0, 2.2) + 0.08 * Eigen::Vector2d(6.3, 1.8)) / 0.40;
  EXPECT_LT((m.anchors()[1].position.head<2>() - union_centroid).norm(), 0.03) << m.anchors()[1].position.transpose();
}

TEST(Anchoring, PiecesOfAPatchSplitByAnObstacleAreOnePatchWhereTheirFootprintsAre) {
  // The crossroads at (3, 0) anchored; the next one, at (5, 0), seen 3 m ahead from a camera 0.5 m
  // up at (2, 0), split in two by an obstacle in front of it. Each piece's uncertainty lies
  // along its line of sight (0.3 m in range, 0.02 m across it), as stereo gives it.
  const Eigen::Vector3d eye(2.0, 0.0, 0.5);
  const auto piece = [&](double y0, double y1) {
    const Eigen::Vector3d at(5.0, 0.5 * (y0 + y1), 0.0);
    Percept p = percept("CrossRoads", FeatureClass::kColor, false, at, 0.9);
    const Eigen::Vector3d ray = (at - eye).normalized();
    p.covariance = 0.09 * ray * ray.transpose() + 0.0004 * (Eigen::Matrix3d::Identity() - ray * ray.transpose());
    p.footprint = {{{4.6, y0}, {5.4, y0}, {5.4, y1}, {4.6, y1}}};
    return p;
  };
  Percept before = percept("CrossRoads", FeatureClass::kColor, false, {3.0, 0.0, 0.0}, 0.9);
  before.footprint = {{{2.6, -0.4}, {3.4, -0.4}, {3.4, 0.4}, {2.6, 0.4}}};
  AnchorManager m;
  m.update({before}, still(0.0));
  m.update({before, piece(0.05, 0.4), piece(-0.4, -0.1)}, still(0.1));
  ASSERT_EQ(m.anchors().size(), 2u) << "the pieces are one new patch";
  EXPECT_LT((m.anchors()[0].position - Eigen::Vector3d(3.0, 0.0, 0.0)).norm(), 0.03)
      << "the patch before stays where it is: " << m.anchors()[0].position.transpose();
  const Eigen::Vector2d union_centroid(5.0, (0.35 * 0.225 - 0.3 * 0.25) / 0.65);
  EXPECT_LT((m.anchors()[1].position.head<2>() - union_centroid).norm(), 0.03) << m.anchors()[1].position.transpose();
  EXPECT_LT(std::abs(m.anchors()[1].position.z()), 0.02) << "on the road";
}

// The base at (x, y) heading yaw, and the frame of its camera there.
Eigen::Isometry3d baseAt(double x, double y, double yaw) {
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.translation() = Eigen::Vector3d(x, y, 0);
  return b;
}
StereoFrame frameAt(double t, double x, double y, double yaw) {
  StereoFrame f;
  f.left_in_odom = heading(x, y, yaw);
  f.time = t;
  return f;
}

TEST(Anchoring, AfterATurnASymbolIsGroundedOnTheNewStreetOnly) {
  // Walking north on x=0 to the crossroads at (0, 2), turning left (west) into y=2. The route:
  // LM1, a crossroads on the start street that is never seen; the turn; LM2, a building on the
  // RIGHT of the new street (PASS), LM3 the crossroads at its end. Standing at the crossroads
  // before the turn, the robot has a building on its right and ahead: beside the street it is
  // about to leave, beyond the crossroads. Once round, the building on the new street's right.
  AnchorManager m;
  RouteContext route;
  route.symbols.push_back({"LM1", "CrossRoads", FeatureClass::kColor, false, "AT", "LOC", 2, "P2", 0});
  route.symbols.push_back({"LM2", "Building", FeatureClass::kTexture, false, "RIGHT", "LOC", 3, "P3", 1});
  route.symbols.push_back({"LM3", "CrossRoads", FeatureClass::kColor, false, "AT", "LOC", 3, "P4", 1});
  m.setRoute(route);
  const Eigen::Vector3d old_face(0.55, 3.0, 0.4), new_face(-1.0, 2.55, 0.4), next_crossroads(-2.0, 2.0, 0.0);
  double t = 0;
  for (int k = 0; k < 3; ++k, t += 0.1) {  // at the crossroads, heading north
    const Eigen::Isometry3d b = baseAt(0, 2, M_PI / 2);
    m.update({percept("Building", FeatureClass::kTexture, false, old_face, 0.9)}, frameAt(t, 0, 2, M_PI / 2), &b);
  }
  EXPECT_EQ(m.forSymbol("LM2"), nullptr) << "the building beside the street being left is not the one the route names";
  for (int k = 0; k < 6; ++k, t += 0.1) {  // turned, heading west
    const Eigen::Isometry3d b = baseAt(0, 2, M_PI);
    m.update({percept("Building", FeatureClass::kTexture, false, new_face, 0.9),
              percept("CrossRoads", FeatureClass::kColor, false, next_crossroads, 0.9)},
             frameAt(t, 0, 2, M_PI), &b);
  }
  EXPECT_EQ(m.street(), 1);
  const Anchor* lm2 = m.forSymbol("LM2");
  ASSERT_NE(lm2, nullptr);
  EXPECT_LT((lm2->position - new_face).norm(), 0.05) << lm2->position.transpose();
  EXPECT_EQ(m.forSymbol("LM1"), nullptr) << "a crossroads of the street left is not grounded by one on the new street";
  const Anchor* lm3 = m.forSymbol("LM3");
  ASSERT_NE(lm3, nullptr) << "the symbol of the street left does not hold up the new street's";
  EXPECT_LT((lm3->position - next_crossroads).norm(), 0.05);
}

TEST(Anchoring, TheStartsLandmarkIsBesideTheStartNotTheNextOneAhead) {
  // "$START(LEFT, Building)": the robot stands beside it (out of the cameras' field); the
  // building 2 m ahead on the left is another one. A PASS's building ahead takes it.
  AnchorManager m;
  RouteContext route;
  RouteSymbol start{"LM1", "Building", FeatureClass::kTexture, false, "LEFT", "LOC", 1, "P1", 0};
  start.at_start = true;
  route.symbols.push_back(start);
  route.symbols.push_back({"LM2", "Building", FeatureClass::kTexture, false, "LEFT", "LOC", 2, "P2", 0});
  m.setRoute(route);
  const Eigen::Isometry3d b = baseAt(0, 0, 0);
  m.update({percept("Building", FeatureClass::kTexture, false, {2.0, 0.55, 0.4}, 0.9)}, frameAt(0, 0, 0, 0), &b);
  EXPECT_EQ(m.forSymbol("LM1"), nullptr);
  ASSERT_NE(m.forSymbol("LM2"), nullptr);
}

TEST(Anchoring, SteppingAsideIsNoTurn) {
  // The heading off the street's by more than turn_angle for a moment (round something on the
  // street) is not a turn into another street.
  AnchorManager m;
  double t = 0;
  for (double yaw : {0.0, 1.2, 1.2, 0.0, 0.0}) {
    const Eigen::Isometry3d b = baseAt(t, 0, yaw);
    m.update({}, frameAt(t, t, 0, yaw), &b);
    t += 0.1;
  }
  EXPECT_EQ(m.street(), 0);
}

TEST(Anchoring, DefiniteLandmarkSeenInTwoPlacesIsReported) {
  AnchorManager m;
  m.update({percept("KarStadt", FeatureClass::kSymbol, true, {2, -1, 0.5}, 0.95)}, still(0.0));
  m.update({percept("KarStadt", FeatureClass::kSymbol, true, {2.01, -1, 0.5}, 0.95)}, still(0.1));
  ASSERT_EQ(m.anchors().size(), 1u);
  EXPECT_TRUE(m.reports().empty());
  m.update({percept("KarStadt", FeatureClass::kSymbol, true, {2, 3, 0.5}, 0.9)}, still(0.2));
  ASSERT_EQ(m.anchors().size(), 1u) << "a definite landmark keeps one anchor";
  ASSERT_EQ(m.reports().size(), 1u);
  EXPECT_EQ(m.reports()[0].kind, AnchorReport::kConflict);
  EXPECT_NE(m.reports()[0].text.find("two places"), std::string::npos) << m.reports()[0].text;
  EXPECT_LT((m.anchors()[0].position - Eigen::Vector3d(2, -1, 0.5)).norm(), 0.02) << "the outlier is not fused";
}

TEST(Anchoring, DefiniteLandmarkSeenBrieflyInOnePlaceAndOftenInAnotherMovesThere) {
  // A false RailwayStation for 0.3 s (a brown box under a dim light), lost; then the real one,
  // 4 m on: the anchor moves once the real one has the more sightings, not before.
  AnchorManager m;
  double t = 0;
  const auto frame = [&](std::vector<Percept> ps) {
    m.update(ps, still(t));
    t += 0.1;
  };
  for (int k = 0; k < 3; ++k) frame({percept("RailwayStation", FeatureClass::kShape, true, {2, -1, 0.2}, 0.75)});
  for (int k = 0; k < 15; ++k) frame({});
  ASSERT_EQ(m.anchors().size(), 1u);
  ASSERT_EQ(m.anchors()[0].state, AnchorState::kLost);
  const Eigen::Vector3d real(2, 3, 0.4);
  for (int k = 0; k < 3; ++k) frame({percept("RailwayStation", FeatureClass::kShape, true, real, 0.95)});
  EXPECT_LT((m.anchors()[0].position - Eigen::Vector3d(2, -1, 0.2)).norm(), 0.02) << "as many sightings: it stays";
  frame({percept("RailwayStation", FeatureClass::kShape, true, real, 0.95)});
  ASSERT_EQ(m.anchors().size(), 1u) << "a definite landmark keeps one anchor";
  EXPECT_LT((m.anchors()[0].position - real).norm(), 0.02) << m.anchors()[0].position.transpose();
  EXPECT_EQ(m.anchors()[0].observations, 4);
  ASSERT_FALSE(m.reports().empty());
  EXPECT_NE(m.reports().back().text.find("moved"), std::string::npos) << m.reports().back().text;
}

TEST(Anchoring, DefiniteLandmarkSeenOftenStaysWhenSeenBrieflyElsewhere) {
  AnchorManager m;
  double t = 0;
  for (int k = 0; k < 10; ++k, t += 0.1) m.update({percept("KarStadt", FeatureClass::kSymbol, true, {2, -1, 0.5}, 0.95)}, still(t));
  for (int k = 0; k < 15; ++k, t += 0.1) m.update({}, still(t));
  for (int k = 0; k < 10; ++k, t += 0.1) m.update({percept("KarStadt", FeatureClass::kSymbol, true, {2, 3, 0.5}, 0.9)}, still(t));
  EXPECT_LT((m.anchors()[0].position - Eigen::Vector3d(2, -1, 0.5)).norm(), 0.02);
}

TEST(Anchoring, DefiniteLandmarkNotRecognisedIsGroundedByTheRouteRelations) {
  // "pass the Building on the LEFT and BurgerKing on the RIGHT" (segment 4 of Fig. 4): the
  // logo is not recognised (too few SIFT points), a weak candidate of its hue is on the right.
  AnchorManager m;
  RouteContext route;
  route.symbols.push_back({"LM6", "Building", FeatureClass::kTexture, false, "LEFT", "LOC", 4, "P5"});
  route.symbols.push_back({"LM7", "BurgerKing", FeatureClass::kSymbol, true, "RIGHT", "LOC", 4, "P6"});
  m.setRoute(route);
  m.update({percept("Building", FeatureClass::kTexture, false, {1.5, 0.8, 0.4}, 0.9),
            percept("BurgerKing", FeatureClass::kSymbol, true, {1.5, -0.8, 0.5}, 0.3, true),
            percept("Lidl", FeatureClass::kSymbol, true, {1.5, 0.7, 0.5}, 0.3, true)},
           still(0.0));
  const Anchor* bk = m.forSymbol("LM7");
  ASSERT_NE(bk, nullptr);
  EXPECT_EQ(bk->name, "BurgerKing");
  EXPECT_LT(bk->position.y(), 0) << "the candidate on the right";
  EXPECT_GT(bk->choice_confidence, 0.2);
  EXPECT_LT(bk->choice_confidence, 0.6) << "a choice by relations is less sure than a recognition";
  bool reported = false;
  for (const AnchorReport& r : m.reports())
    if (r.kind == AnchorReport::kNotRecognised && r.symbol == "LM7") reported = true;
  EXPECT_TRUE(reported);
  EXPECT_NE(m.forSymbol("LM6"), nullptr);
}

TEST(Anchoring, IndefinitePercepstGateAndLifecycleStates) {
  AnchoringOptions o;
  o.lost_after = 0.5;
  AnchorManager m(o);
  m.update({percept("CrossRoads", FeatureClass::kColor, false, {2, 0, 0}, 0.9)}, still(0.0));
  EXPECT_EQ(m.anchors()[0].state, AnchorState::kFound);
  m.update({percept("CrossRoads", FeatureClass::kColor, false, {2.1, 0, 0}, 0.9)}, still(0.1));
  EXPECT_EQ(m.anchors().size(), 1u);
  EXPECT_EQ(m.anchors()[0].state, AnchorState::kTracked);
  m.update({percept("CrossRoads", FeatureClass::kColor, false, {4, 0, 0}, 0.9)}, still(0.2));  // the next one
  EXPECT_EQ(m.anchors().size(), 2u);
  m.update({}, still(0.8));
  EXPECT_EQ(m.anchors()[0].state, AnchorState::kLost);
  m.update({percept("CrossRoads", FeatureClass::kColor, false, {2.05, 0.05, 0}, 0.9)}, still(0.9));
  EXPECT_EQ(m.anchors().size(), 2u);
  EXPECT_EQ(m.anchors()[0].state, AnchorState::kReacquired);
  m.update({percept("CrossRoads", FeatureClass::kColor, false, {2.05, 0.05, 0}, 0.9)}, still(1.0));
  EXPECT_EQ(m.anchors()[0].state, AnchorState::kTracked);
}

}  // namespace
}  // namespace landmark_anchoring

namespace landmark_anchoring {
namespace {

std::vector<Percept> symbolsOf(const std::vector<Percept>& ps) {
  std::vector<Percept> out;
  for (const Percept& p : ps)
    if (p.feature_class == FeatureClass::kSymbol) out.push_back(p);
  return out;
}

RecognizerOptions siftEveryFrame() {
  RecognizerOptions o;
  o.sift_revisit = 0;
  return o;
}

TEST(Recognition, ARegionSiftFoundNoLogoOnIsNotSearchedAgainAndGivesTheSamePercepts) {
  // North along x=3 towards O2's three orange traffic cones (BurgerKing's hue, no logo), 4 s at
  // 0.2 m/s: SIFT runs on them a third as often or less, and each frame's Symbol percepts are
  // those of SIFT on every frame.
  Walker remembering, searching(city().scene(), siftEveryFrame());
  int searches_remembering = 0, searches_searching = 0;
  for (double y = 1.4; y <= 2.2 + 1e-9; y += 0.02) {
    const Eigen::Isometry3d pose = heading(5.95, y, M_PI / 2, 0.2);
    remembering.step(pose);
    searching.step(pose);
    searches_remembering += remembering.rec.timing().sift_searches;
    searches_searching += searching.rec.timing().sift_searches;
    const std::vector<Percept> a = symbolsOf(remembering.last), b = symbolsOf(searching.last);
    ASSERT_EQ(a.size(), b.size()) << "y " << y;
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].name, b[i].name) << "y " << y;
      EXPECT_EQ(a[i].weak, b[i].weak) << "y " << y;
      EXPECT_EQ(a[i].roi, b[i].roi) << "y " << y;
      EXPECT_LT((a[i].position - b[i].position).norm(), 1e-9) << "y " << y;
    }
  }
  EXPECT_GE(searches_searching, 40) << "SIFT runs on the cones: the walk tests what it says";
  EXPECT_LT(searches_remembering, searches_searching / 3);
}

TEST(Recognition, ALogoMissedFarAwayIsRecognisedWithinASecondOfSiftOnEveryFrame) {
  // East along street y=1 towards KarStadt from where it is too small for SIFT: the first
  // frame it is recognised in comes at most sift_revisit (1 s) after the first with SIFT on
  // every frame, and from then on it is recognised in as many frames.
  const auto firstRecognised = [](Walker* w, int* frames) {
    double first = -1;
    *frames = 0;
    for (double x = -3.0; x <= 0.6 + 1e-9; x += 0.04) {
      w->step(heading(x, 2.0, -0.35));
      for (const Percept& p : w->last)
        if (p.name == "KarStadt" && !p.weak) {
          if (first < 0) first = w->t - 0.1;
          ++*frames;
          break;
        }
    }
    return first;
  };
  Walker remembering, searching(city().scene(), siftEveryFrame());
  int n_remembering, n_searching;
  const double t_remembering = firstRecognised(&remembering, &n_remembering);
  const double t_searching = firstRecognised(&searching, &n_searching);
  ASSERT_GT(t_searching, 0.5) << "KarStadt is first too far for SIFT: the walk tests what it says";
  ASSERT_GE(t_remembering, 0);
  EXPECT_LE(t_remembering, t_searching + 1.0 + 1e-6);
  EXPECT_GE(n_remembering, n_searching - 10);
}

}  // namespace
}  // namespace landmark_anchoring
