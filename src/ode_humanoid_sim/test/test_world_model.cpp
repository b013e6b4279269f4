// SDF world -> WorldModel: the shipped miniature city against shared/CITY.md, a small
// hand-written world with known numbers, and one bad input per documented error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "ode_humanoid_sim/physics.h"
#include "ode_humanoid_sim/world_model.h"

namespace ode_humanoid_sim {
namespace {

const std::string kWorlds = WORLD_DATA_DIR;
constexpr double kRobotHeight = 0.57;

const WorldModel& city() {
  static const WorldModel w = WorldModel::fromSdfFile(CITY_WORLD);
  return w;
}

// CITY.md's landmark table, written out again.
struct Row {
  const char* name;
  FeatureClass cls;
  Eigen::Vector2i block;
  StreetRef street;
  Eigen::Vector2i a, b;
};
const std::vector<Row>& table() {
  static const std::vector<Row> rows = {
      {"TownHall", FeatureClass::kShape, {-1, 0}, {'x', 0}, {0, 0}, {0, 1}},
      {"KarStadt", FeatureClass::kSymbol, {0, 0}, {'y', 1}, {0, 1}, {1, 1}},
      {"Lidl", FeatureClass::kSymbol, {0, 1}, {'y', 1}, {0, 1}, {1, 1}},
      {"BurgerKing", FeatureClass::kSymbol, {1, 0}, {'y', 1}, {1, 1}, {2, 1}},
      {"Parking", FeatureClass::kColor, {2, 1}, {'y', 1}, {2, 1}, {3, 1}},
      {"RailwayStation", FeatureClass::kShape, {3, 0}, {'x', 3}, {3, 0}, {3, 1}},
      {"McDonalds", FeatureClass::kSymbol, {1, 2}, {'x', 2}, {2, 2}, {2, 3}},
      {"Saturn", FeatureClass::kSymbol, {0, 2}, {'y', 2}, {0, 2}, {1, 2}},
  };
  return rows;
}

// An axis-aligned rectangle on the ground.
struct Area {
  std::string what;
  Eigen::Vector2d lo, hi;
  bool overlaps(const Eigen::AlignedBox3d& b, double margin = 0.0) const {
    return b.min().x() < hi.x() + margin && b.max().x() > lo.x() - margin &&
           b.min().y() < hi.y() + margin && b.max().y() > lo.y() - margin;
  }
};

// The driving area of the street segment from intersection a to its neighbour b.
Area segment(const StreetRef& s, const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
  const double P = city().pitch(), h = city().streetWidth() / 2;
  Area r;
  r.what = std::string(1, s.axis) + "=" + std::to_string(s.index) + " I(" + std::to_string(a.x()) +
           "," + std::to_string(a.y()) + ")-I(" + std::to_string(b.x()) + "," +
           std::to_string(b.y()) + ")";
  if (s.axis == 'x') {
    r.lo = {s.index * P - h, std::min(a.y(), b.y()) * P + h};
    r.hi = {s.index * P + h, std::max(a.y(), b.y()) * P - h};
  } else {
    r.lo = {std::min(a.x(), b.x()) * P + h, s.index * P - h};
    r.hi = {std::max(a.x(), b.x()) * P - h, s.index * P + h};
  }
  return r;
}

// Every street segment and every crossroads of the 4 x 4 grid.
std::vector<Area> streets() {
  const double P = city().pitch(), h = city().streetWidth() / 2;
  std::vector<Area> out;
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < 3; ++j) {
      out.push_back(segment({'x', k}, {k, j}, {k, j + 1}));
      out.push_back(segment({'y', k}, {j, k}, {j + 1, k}));
    }
    for (int j = 0; j < 4; ++j)
      out.push_back({"I(" + std::to_string(k) + "," + std::to_string(j) + ")",
                     {k * P - h, j * P - h}, {k * P + h, j * P + h}});
  }
  return out;
}

std::vector<const WorldBox*> boxesOf(const std::string& model) {
  std::vector<const WorldBox*> out;
  for (const WorldBox& b : city().staticBoxes())
    if (b.model == model) out.push_back(&b);
  return out;
}

TEST(City, LoadsWithItsGridAndTexturedBoxes) {
  const WorldModel& w = city();
  EXPECT_EQ(w.name(), "miniature_city");
  EXPECT_DOUBLE_EQ(w.pitch(), 2.0);
  EXPECT_DOUBLE_EQ(w.streetWidth(), 0.8);
  EXPECT_TRUE(w.intersection(3, 2).isApprox(Eigen::Vector3d(6, 4, 0)));
  EXPECT_GT(w.scene().boxes.size(), 100u);
  EXPECT_GT(w.staticBoxes().size(), 30u);
  size_t textured = 0;
  for (const SceneBox& b : w.scene().boxes) {
    EXPECT_TRUE((b.size.array() > 0).all()) << b.name;
    if (b.texture.empty()) continue;
    ++textured;
    EXPECT_TRUE(std::filesystem::path(b.texture).is_absolute()) << b.texture;
    EXPECT_TRUE(std::filesystem::is_regular_file(b.texture)) << b.texture;
  }
  EXPECT_GT(textured, 40u);
  EXPECT_LT(w.scene().sun_direction.z(), 0.0);  // the sun shines down
}

TEST(City, EveryLandmarkOfTheTableFacesItsStreetBetweenItsIntersections) {
  const WorldModel& w = city();
  const double P = w.pitch(), h = w.streetWidth() / 2;
  for (const Row& row : table()) {
    SCOPED_TRACE(row.name);
    int count = 0;
    for (const Landmark& l : w.landmarks()) count += l.name == row.name;
    ASSERT_EQ(count, 1);
    const Landmark& l = *w.landmark(row.name);
    EXPECT_EQ(l.feature_class, row.cls);
    EXPECT_TRUE(l.definite);
    ASSERT_TRUE(l.has_block && l.has_street && l.has_facade);
    EXPECT_EQ(l.block, row.block);
    EXPECT_TRUE(l.street == row.street);
    EXPECT_EQ(l.between[0], row.a);
    EXPECT_EQ(l.between[1], row.b);
    // across the street: on the block's side, off the street, close to it
    const int k = row.street.axis == 'x' ? 0 : 1;
    const double line = row.street.index * P;
    const double into_block = row.block[k] == row.street.index ? 1.0 : -1.0;
    const double across = (l.facade_centre[k] - line) * into_block;
    EXPECT_GT(across, h);
    EXPECT_LT(across, h + 0.25 * P);
    // along the street: between the two intersections, beyond their crossroads
    const double a = row.a[1 - k] * P, b = row.b[1 - k] * P;
    EXPECT_GT(l.facade_centre[1 - k], std::min(a, b) + h);
    EXPECT_LT(l.facade_centre[1 - k], std::max(a, b) - h);
    // the normal points into the named street
    Eigen::Vector3d toward = Eigen::Vector3d::Zero();
    toward[k] = -into_block;
    EXPECT_GT(l.facade_normal.dot(toward), 0.999) << l.facade_normal.transpose();
    EXPECT_NEAR(l.facade_normal.norm(), 1.0, 1e-9);
    EXPECT_GT(l.facade_size.x(), 0.3);
    if (row.cls != FeatureClass::kColor) {  // a wall facing the cameras at 0.5 m
      EXPECT_GT(l.facade_size.y(), 0.3);
      EXPECT_LT(l.facade_centre.z() - l.facade_size.y() / 2, 0.5);
      EXPECT_GT(l.facade_centre.z() + l.facade_size.y() / 2, 0.5);
    }
    if (row.cls == FeatureClass::kSymbol) {
      EXPECT_FALSE(l.facade_texture.empty());
      EXPECT_NE(l.facade_texture.find("logo"), std::string::npos) << l.facade_texture;
    }
  }
  std::set<std::string> logos;
  for (const Row& row : table())
    if (row.cls == FeatureClass::kSymbol) logos.insert(w.landmark(row.name)->facade_texture);
  EXPECT_EQ(logos.size(), 5u);  // each its own
}

double topOf(const std::string& model) {
  double z = 0;
  for (const WorldBox* b : boxesOf(model)) z = std::max(z, b->bounds().max().z());
  return z;
}

TEST(City, TownHallHasATowerAndTheStationAnArchedRoof) {
  const WorldModel& w = city();
  double buildings = 0;
  for (const Landmark& l : w.landmarks())
    if (l.name == "Building") buildings = std::max(buildings, topOf(l.model));
  ASSERT_GT(buildings, 0);
  const std::string townhall = w.landmark("TownHall")->model;
  EXPECT_GT(topOf(townhall), 1.4 * buildings);
  // the tower is much narrower than the hall below it
  double tower_width = 1e9;
  for (const WorldBox* b : boxesOf(townhall))
    if (b->bounds().max().z() > 1.2 * buildings)
      tower_width = std::min(tower_width, b->bounds().sizes().head<2>().maxCoeff());
  EXPECT_LT(tower_width, 0.5 * (w.pitch() - w.streetWidth()));

  // station: boxes stacked above the walls, narrower and narrower across the street,
  // each running the hall's length along it
  const Landmark& station = *w.landmark("RailwayStation");
  std::vector<const WorldBox*> boxes = boxesOf(station.model);
  std::sort(boxes.begin(), boxes.end(), [](const WorldBox* a, const WorldBox* b) {
    return a->bounds().min().z() < b->bounds().min().z();
  });
  ASSERT_GE(boxes.size(), 5u);
  const int across = station.street.axis == 'x' ? 0 : 1;
  for (size_t i = 1; i < boxes.size(); ++i) {
    const Eigen::Vector3d lower = boxes[i - 1]->bounds().sizes(), upper = boxes[i]->bounds().sizes();
    EXPECT_NEAR(boxes[i]->bounds().min().z(), boxes[i - 1]->bounds().max().z(), 1e-6);
    EXPECT_LT(upper[across], lower[across]) << boxes[i]->name;
    EXPECT_GE(upper[1 - across], lower[1 - across] - 1e-9);  // the hall's length
  }
  EXPECT_LT(boxes.back()->bounds().sizes()[across], 0.6 * boxes.front()->bounds().sizes()[across]);
  EXPECT_GT(boxes.back()->bounds().sizes()[1 - across], 2 * boxes.back()->bounds().sizes()[across]);
}

TEST(City, ParkingIsAnOpenColouredLot) {
  const WorldModel& w = city();
  const double P = w.pitch(), h = w.streetWidth() / 2;
  const Area block{"B(2,1)", {2 * P + h, P + h}, {3 * P - h, 2 * P - h}};
  for (const WorldBox& b : w.staticBoxes()) EXPECT_FALSE(block.overlaps(b.bounds())) << b.name;
  const Landmark& lot = *w.landmark("Parking");
  const SceneBox* patch = nullptr;
  for (const SceneBox& b : w.scene().boxes)
    if (b.name == lot.facade_visual) patch = &b;
  ASSERT_NE(patch, nullptr);
  EXPECT_LT(patch->size.z(), 0.01);
  EXPECT_LE(patch->pose.translation().z() + patch->size.z() / 2, 1e-9);  // not above ground
  EXPECT_GT(patch->size.x() * patch->size.y(), 0.5 * (P - 2 * h) * (P - 2 * h));
  EXPECT_FALSE(patch->texture.empty());
}

TEST(City, EveryOtherBlockHasABuildingLeavingAPavement) {
  const WorldModel& w = city();
  const double P = w.pitch();
  std::set<std::pair<int, int>> landmark_blocks;
  for (const Row& row : table()) landmark_blocks.insert({row.block.x(), row.block.y()});
  std::map<std::pair<int, int>, const Landmark*> buildings;
  for (const Landmark& l : w.landmarks())
    if (l.name == "Building") {
      EXPECT_EQ(l.feature_class, FeatureClass::kTexture);
      EXPECT_FALSE(l.definite);
      ASSERT_TRUE(l.has_block);
      EXPECT_TRUE(buildings.emplace(std::make_pair(l.block.x(), l.block.y()), &l).second);
    }
  for (int bx = -1; bx <= 3; ++bx)
    for (int by = -1; by <= 3; ++by) {
      SCOPED_TRACE("B(" + std::to_string(bx) + "," + std::to_string(by) + ")");
      if (bx == 2 && by == 1) continue;  // the parking lot
      const Eigen::Vector2d centre((bx + 0.5) * P, (by + 0.5) * P);
      const Area here{"centre", centre.array() - 1e-3, centre.array() + 1e-3};
      const bool landmark = landmark_blocks.count({bx, by}) > 0;
      EXPECT_EQ(buildings.count({bx, by}), landmark ? 0u : 1u);
      bool built = false;
      for (const WorldBox& b : w.staticBoxes()) {
        if (!here.overlaps(b.bounds())) continue;
        built = true;
        if (!landmark) {
          EXPECT_EQ(b.model, buildings.at({bx, by})->model);
          EXPECT_GT(b.bounds().max().z(), 0.75 * 1.5 * kRobotHeight);
          EXPECT_LT(b.bounds().max().z(), 1.25 * 1.5 * kRobotHeight);
        }
      }
      EXPECT_TRUE(built);
    }
  // a pavement of at least 5 cm between every street and every building
  const std::vector<Area> all = streets();
  for (const WorldBox& b : w.staticBoxes()) {
    if (b.model.rfind("obstacle", 0) == 0) continue;
    for (const Area& s : all) EXPECT_FALSE(s.overlaps(b.bounds(), 0.05)) << b.name << " " << s.what;
  }
}

TEST(City, EveryIntersectionIsAnAlikeCrossroads) {
  const WorldModel& w = city();
  std::set<std::pair<int, int>> at;
  std::set<std::string> textures;
  for (const Landmark& l : w.landmarks()) {
    if (l.name != "CrossRoads") continue;
    EXPECT_EQ(l.feature_class, FeatureClass::kColor);
    EXPECT_FALSE(l.definite);
    ASSERT_TRUE(l.has_at);
    EXPECT_TRUE(at.insert({l.at.x(), l.at.y()}).second);
    int patches = 0;
    for (const SceneBox& b : w.scene().boxes)
      if (b.name.rfind(l.model + "/", 0) == 0) {
        ++patches;
        EXPECT_TRUE(b.pose.translation().head<2>().isApprox(
            w.intersection(l.at.x(), l.at.y()).head<2>(), 1e-9));
        EXPECT_NEAR(b.size.x(), w.streetWidth(), 1e-9);
        EXPECT_NEAR(b.size.y(), w.streetWidth(), 1e-9);
        textures.insert(b.texture);
      }
    EXPECT_EQ(patches, 1);
  }
  EXPECT_EQ(at.size(), 16u);
  EXPECT_EQ(textures.size(), 1u);
}

TEST(City, StreetsAreFreeButForTheThreeObstacles) {
  const WorldModel& w = city();
  const double P = w.pitch(), W = w.streetWidth(), h = W / 2;
  struct Where {
    const char* name;
    StreetRef street;
    Eigen::Vector2i a, b;
  };
  const std::vector<Where> expected = {{"O1", {'y', 1}, {1, 1}, {2, 1}},
                                       {"O2", {'x', 3}, {3, 1}, {3, 2}},
                                       {"O3", {'y', 2}, {2, 2}, {3, 2}}};
  ASSERT_EQ(w.obstacles().size(), 3u);
  std::map<std::string, std::string> segment_of_model;
  for (const Where& e : expected) {
    SCOPED_TRACE(e.name);
    const Obstacle* o = w.obstacle(e.name);
    ASSERT_NE(o, nullptr);
    EXPECT_TRUE(o->street == e.street);
    EXPECT_EQ(o->between[0], e.a);
    EXPECT_EQ(o->between[1], e.b);
    ASSERT_FALSE(o->boxes.empty());
    const Area seg = segment(e.street, e.a, e.b);
    EXPECT_GE(o->bounds.min().x(), seg.lo.x() - 1e-9);
    EXPECT_GE(o->bounds.min().y(), seg.lo.y() - 1e-9);
    EXPECT_LE(o->bounds.max().x(), seg.hi.x() + 1e-9);
    EXPECT_LE(o->bounds.max().y(), seg.hi.y() + 1e-9);
    EXPECT_GT(o->bounds.max().z(), 0.15);  // something a robot has to walk round
    segment_of_model[o->model] = seg.what;
  }
  // no other collision box on any street, and the obstacles on their own segment only
  for (const Area& s : streets())
    for (const WorldBox& b : w.staticBoxes()) {
      if (!s.overlaps(b.bounds())) continue;
      auto it = segment_of_model.find(b.model);
      EXPECT_TRUE(it != segment_of_model.end() && it->second == s.what) << b.name << " on " << s.what;
    }

  // O1: the northern half of street y=1, mid-block
  const Eigen::AlignedBox3d o1 = w.obstacle("O1")->bounds;
  EXPECT_GE(o1.min().y(), P - 1e-9);            // the southern half is free
  EXPECT_LE(o1.min().y(), P + 0.05 * W);        // ... and the northern half covered
  EXPECT_GE(o1.max().y(), P + 0.45 * W);
  EXPECT_NEAR(o1.center().x(), 1.5 * P, 0.02 * P);
  // O2: three cones, a lane left to pass them
  const Obstacle& o2 = *w.obstacle("O2");
  std::vector<Eigen::Vector2d> cones;
  for (const WorldBox& b : o2.boxes) {
    const Eigen::Vector2d c = b.pose.translation().head<2>();
    if (std::none_of(cones.begin(), cones.end(), [&](const Eigen::Vector2d& o) {
          return (o - c).norm() < 0.05;
        }))
      cones.push_back(c);
  }
  EXPECT_EQ(cones.size(), 3u);
  const double lane = std::max(o2.bounds.min().x() - (3 * P - h), (3 * P + h) - o2.bounds.max().x());
  EXPECT_GE(lane, 0.3);  // the robot is about 0.26 m across its arms
  // O3: in the middle of street y=2, room on either side
  const Eigen::AlignedBox3d o3 = w.obstacle("O3")->bounds;
  EXPECT_NEAR(o3.center().y(), 2 * P, 0.02 * W);
  EXPECT_NEAR(o3.center().x(), 2.5 * P, 0.1 * P);
  EXPECT_GE(o3.min().y() - (2 * P - h), 0.3 - 1e-9);
  EXPECT_GE((2 * P + h) - o3.max().y(), 0.3 - 1e-9);
}

TEST(City, GoesIntoThePhysics) {
  PhysicsWorld physics;
  city().addTo(physics);
  for (int i = 0; i < 10; ++i) physics.step();
  EXPECT_NEAR(physics.time(), 10 * physics.options().step, 1e-12);
}

// ---------------------------------------------------------------- a world with known numbers

TEST(SmallWorld, PosesFacadesTexturesAndLight) {
  const WorldModel w = WorldModel::fromSdfFile(kWorlds + "/good.world");
  EXPECT_EQ(w.name(), "tiny");
  EXPECT_DOUBLE_EQ(w.pitch(), 2.5);
  EXPECT_DOUBLE_EQ(w.streetWidth(), 0.6);
  EXPECT_TRUE(w.scene().ambient.isApprox(Eigen::Vector3f(0.3f, 0.3f, 0.3f)));
  EXPECT_TRUE(w.scene().sky_color.isApprox(Eigen::Vector3f(0.5f, 0.6f, 0.7f)));
  EXPECT_TRUE(w.scene().sun_direction.isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE(w.scene().sun_color.isApprox(Eigen::Vector3f(0.5f, 0.4f, 0.3f)));

  ASSERT_EQ(w.scene().boxes.size(), 2u);
  const SceneBox& front = w.scene().boxes[0];
  EXPECT_EQ(front.name, "shop/link/front");
  // model (1, 2) turned 90 degrees, link 0.5 ahead, visual 0.2 to its right, 0.4 up
  EXPECT_TRUE(front.pose.translation().isApprox(Eigen::Vector3d(1.2, 2.5, 0.4), 1e-9))
      << front.pose.translation().transpose();
  EXPECT_TRUE(front.pose.linear().col(0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-9));
  EXPECT_TRUE(front.size.isApprox(Eigen::Vector3d(0.6, 0.02, 0.5)));
  EXPECT_TRUE(front.color.isApprox(Eigen::Vector3f(0.8f, 0.1f, 0.1f)));
  EXPECT_EQ(front.texture, std::filesystem::weakly_canonical(kWorlds + "/textures/tile.png").string());
  EXPECT_DOUBLE_EQ(front.texture_tile, 0.25);
  EXPECT_TRUE(w.scene().boxes[1].texture.empty());
  EXPECT_DOUBLE_EQ(w.scene().boxes[1].texture_tile, 0.0);

  ASSERT_EQ(w.staticBoxes().size(), 3u);
  EXPECT_EQ(w.staticBoxes()[0].name, "shop/link/body");
  EXPECT_EQ(w.staticBoxes()[0].model, "shop");
  EXPECT_TRUE(w.staticBoxes()[0].pose.translation().isApprox(Eigen::Vector3d(1, 2.5, 0.2), 1e-9));
  const Eigen::AlignedBox3d body = w.staticBoxes()[0].bounds();  // 0.4 x 0.3 turned
  EXPECT_TRUE(body.min().isApprox(Eigen::Vector3d(0.85, 2.3, 0), 1e-9)) << body.min().transpose();
  EXPECT_TRUE(body.max().isApprox(Eigen::Vector3d(1.15, 2.7, 0.4), 1e-9)) << body.max().transpose();

  ASSERT_EQ(w.landmarks().size(), 2u);
  const Landmark& shop = *w.landmark("Shop");
  EXPECT_EQ(shop.model, "shop");
  EXPECT_EQ(shop.feature_class, FeatureClass::kSymbol);
  EXPECT_TRUE(shop.definite);
  EXPECT_EQ(shop.block, Eigen::Vector2i(0, 1));
  EXPECT_TRUE(shop.street == (StreetRef{'x', 1}));
  EXPECT_EQ(shop.between[0], Eigen::Vector2i(1, 1));
  EXPECT_EQ(shop.between[1], Eigen::Vector2i(1, 2));
  ASSERT_TRUE(shop.has_facade);
  EXPECT_EQ(shop.facade_visual, "shop/link/front");
  EXPECT_TRUE(shop.facade_normal.isApprox(Eigen::Vector3d(1, 0, 0), 1e-9));  // local -y
  EXPECT_TRUE(shop.facade_centre.isApprox(Eigen::Vector3d(1.21, 2.5, 0.4), 1e-9))
      << shop.facade_centre.transpose();
  EXPECT_TRUE(shop.facade_size.isApprox(Eigen::Vector2d(0.6, 0.5)));
  EXPECT_EQ(shop.facade_texture, front.texture);
  const Landmark& cross = *w.landmark("CrossRoads");
  EXPECT_FALSE(cross.definite);
  EXPECT_TRUE(cross.has_at);
  EXPECT_FALSE(cross.has_block || cross.has_street || cross.has_facade);
  EXPECT_EQ(cross.at, Eigen::Vector2i(0, 0));
  EXPECT_STREQ(featureClassName(cross.feature_class), "Color");

  ASSERT_EQ(w.obstacles().size(), 1u);
  const Obstacle& o = w.obstacles()[0];
  EXPECT_EQ(o.name, "O9");
  EXPECT_TRUE(o.street == (StreetRef{'y', 1}));
  EXPECT_EQ(o.boxes.size(), 2u);
  EXPECT_TRUE(o.bounds.min().isApprox(Eigen::Vector3d(1.0, 2.45, 0), 1e-9));
  EXPECT_TRUE(o.bounds.max().isApprox(Eigen::Vector3d(1.5, 2.65, 0.2), 1e-9));
}

TEST(SmallWorld, FromAStringResolvesTexturesAgainstTheBaseDirectory) {
  std::ifstream in(kWorlds + "/good.world");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const WorldModel w = WorldModel::fromSdfString(xml, "inline", kWorlds);
  EXPECT_EQ(w.scene().boxes[0].texture,
            std::filesystem::weakly_canonical(kWorlds + "/textures/tile.png").string());
  try {
    WorldModel::fromSdfString(xml, "inline", "/nonexistent");
    FAIL() << "no WorldError";
  } catch (const WorldError& e) {
    EXPECT_EQ(e.source(), "inline");
    EXPECT_NE(e.reason().find("textures/tile.png"), std::string::npos) << e.reason();
  }
}

// ---------------------------------------------------------------- errors

std::string errorOf(const std::string& file) {
  const std::string path = kWorlds + "/" + file;
  try {
    WorldModel::fromSdfFile(path);
  } catch (const WorldError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    return e.reason();
  }
  ADD_FAILURE() << "no WorldError for " << file;
  return "";
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(WorldErrors, NamesTheFileElementAndFault) {
  std::string r = errorOf("malformed.world");
  EXPECT_HAS(r, "malformed XML at line 14");  // tinyxml2 names the <model> whose end tag is wrong
  EXPECT_HAS(r, "libsdformat");

  r = errorOf("sphere_collision.world");
  EXPECT_HAS(r, "model 'cones' link 'link' collision 'a'");
  EXPECT_HAS(r, "<sphere>");
  EXPECT_HAS(r, "only <box>");
  EXPECT_HAS(r, "line ");

  r = errorOf("cylinder_visual.world");
  EXPECT_HAS(r, "visual 'patch'");
  EXPECT_HAS(r, "<cylinder>");

  r = errorOf("landmark_missing_faces.world");
  EXPECT_HAS(r, "model 'shop'");
  EXPECT_HAS(r, "<ril:landmark name='Shop'>");
  EXPECT_HAS(r, "missing attribute 'faces'");

  r = errorOf("landmark_unknown_class.world");
  EXPECT_HAS(r, "unknown class 'Smell'");
  EXPECT_HAS(r, "Shape, Color, Symbol or Texture");

  r = errorOf("landmark_bad_facade.world");
  EXPECT_HAS(r, "facade 'back' is not a visual of the model");

  r = errorOf("landmark_bad_between.world");
  EXPECT_HAS(r, "between='I(1,1) I(2,1)' is not a segment of street x=1");

  r = errorOf("missing_texture.world");
  EXPECT_HAS(r, "visual 'front'");
  EXPECT_HAS(r, "texture 'textures/nowhere.png' does not exist");

  r = errorOf("no_city.world");
  EXPECT_HAS(r, "world 'tiny'");
  EXPECT_HAS(r, "missing <ril:city");

  r = errorOf("not_static.world");
  EXPECT_HAS(r, "model 'cross'");
  EXPECT_HAS(r, "is not static");

  r = errorOf("no_such.world");
  EXPECT_HAS(r, "no such file");
}

TEST(WorldErrors, BadAttributeValues) {
  auto error = [](const std::string& from, const std::string& to) {
    std::ifstream in(kWorlds + "/good.world");
    std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = xml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    xml.replace(at, from.size(), to);
    try {
      WorldModel::fromSdfString(xml, "edited", kWorlds);
    } catch (const WorldError& e) {
      return e.reason();
    }
    ADD_FAILURE() << "no WorldError for " << to;
    return std::string();
  };
  EXPECT_HAS(error("pitch=\"2.5\"", "pitch=\"-1\""), "pitch='-1' is not a positive number");
  EXPECT_HAS(error("street_width=\"0.6\"", "street_width=\"3\""), "not less than pitch");
  EXPECT_HAS(error("definite=\"true\"", "definite=\"maybe\""), "definite='maybe' is not true or false");
  EXPECT_HAS(error("block=\"0 1\"", "block=\"B(0,1)\""), "block='B(0,1)' is not 'bx by'");
  EXPECT_HAS(error("block=\"0 1\"", "block=\"3 1\""), "faces='x=1' is not a street beside block B(3,1)");
  EXPECT_HAS(error("faces=\"x=1\"", "faces=\"north\""), "faces='north' is not a street");
  EXPECT_HAS(error("at=\"I(0,0)\"", "at=\"I(0;0)\""), "at='I(0;0)' is not 'I(i,j)'");
  EXPECT_HAS(error(" at=\"I(0,0)\"", ""), "missing attribute 'block' or 'at'");
  EXPECT_HAS(error("<ril:obstacle name=\"O9\"", "<ril:obstacle"), "<ril:obstacle>: missing attribute 'name'");
  EXPECT_HAS(error("tile=\"0.25\"", "tile=\"wide\""), "<ril:texture>: attribute tile='wide'");
}

}  // namespace
}  // namespace ode_humanoid_sim
