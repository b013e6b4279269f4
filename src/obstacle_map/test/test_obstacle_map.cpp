// The obstacle model on synthetic points whose geometry is known: a box in front of the
// sensor, the ground, a far wall beyond the maximum range; the projection to a grid; the .bt
// file and the binary message payload; the triangulation of a disparity image.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "obstacle_map/ground_markings.h"
#include "obstacle_map/obstacle_map.h"
#include "obstacle_map/stereo_points.h"
#include "obstacle_map/voxel_key_set.h"
#include "ril_common/input_error.h"

using obstacle_map::ObstacleMap;
using obstacle_map::ObstacleMapOptions;
using ril_common::OccupancyGrid;
using obstacle_map::ProjectionOptions;
using octomap::point3d;

namespace {

constexpr double kRes = 0.02;
const point3d kSensor(0.0f, 0.0f, 0.5f);
// The box: x in [1.0, 1.2], y in [-0.2, 0.2], z in [0, 0.4]; the sensor sees its front face.
constexpr double kFront = 1.0, kHalfWidth = 0.2, kTop = 0.4;

// What the sensor sees: the box's front face and top (1 cm apart) and the ground between it
// and the box (the ground behind the box is hidden by it).
octomap::Pointcloud boxScene() {
  octomap::Pointcloud pc;
  for (double y = -kHalfWidth + 0.005; y < kHalfWidth; y += 0.01) {
    for (double z = 0.005; z < kTop; z += 0.01) pc.push_back(kFront, y, z);
    for (double x = kFront + 0.005; x < 1.2; x += 0.01) pc.push_back(x, y, kTop);
  }
  for (double x = 0.3; x < kFront; x += 0.01)
    for (double y = -0.3; y <= 0.3; y += 0.01) pc.push_back(x, y, 0.0);
  return pc;
}

// -1 unknown, 0 free, 1 occupied.
int stateAt(const octomap::OcTree& t, double x, double y, double z) {
  const octomap::OcTreeNode* n = t.search(x, y, z);
  return n ? (t.isNodeOccupied(n) ? 1 : 0) : -1;
}

int cellAt(const OccupancyGrid& g, double x, double y) {
  const int ix = static_cast<int>(std::floor((x - g.origin_x) / g.resolution));
  const int iy = static_cast<int>(std::floor((y - g.origin_y) / g.resolution));
  return g.contains(ix, iy) ? g.at(ix, iy) : -2;
}

std::string tempPath(const std::string& name) {
  return "/tmp/obstacle_map_test_" + std::to_string(::getpid()) + "_" + name;
}

// The projection rule applied to every leaf of the tree at once (the independent expectation
// of ObstacleMap::project, which keeps it voxel by voxel): an occupied leaf reaching into the
// band makes its cells occupied; else a free leaf starting at or below its top, free.
OccupancyGrid leavesProjected(const octomap::OcTree& t, const ProjectionOptions& band) {
  double x0, y0, z0, x1, y1, z1;
  t.getMetricMin(x0, y0, z0);
  t.getMetricMax(x1, y1, z1);
  const double r = t.getResolution();
  const double ox = std::round(x0 / r) * r, oy = std::round(y0 / r) * r;
  OccupancyGrid g(static_cast<int>(std::lround((x1 - ox) / r)), static_cast<int>(std::lround((y1 - oy) / r)), r, ox, oy,
                  OccupancyGrid::kUnknown);
  for (int pass = 0; pass < 2; ++pass)
    for (auto it = t.begin_leafs(); it != t.end_leafs(); ++it) {
      const bool occupied = t.isNodeOccupied(*it);
      const double half = it.getSize() / 2, bottom = it.getZ() - half, top = it.getZ() + half;
      if (occupied != (pass == 1) ||
          (occupied ? (top <= band.min_height || bottom >= band.max_height) : bottom > band.max_height))
        continue;
      const int ix0 = static_cast<int>(std::lround((it.getX() - half - ox) / r));
      const int iy0 = static_cast<int>(std::lround((it.getY() - half - oy) / r));
      const int n = static_cast<int>(std::lround(it.getSize() / r));
      for (int iy = iy0; iy < iy0 + n; ++iy)
        for (int ix = ix0; ix < ix0 + n; ++ix) g.at(ix, iy) = occupied ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
    }
  return g;
}

}  // namespace

TEST(ObstacleMap, BoxIsOccupiedWhereItIsAndTheRaysInFrontAreFree) {
  ObstacleMap map(ObstacleMapOptions{});
  const obstacle_map::InsertStats s = map.insert(boxScene(), kSensor);
  EXPECT_GT(s.obstacle_points, 0u);
  EXPECT_GT(s.ground_points, 0u);
  const octomap::OcTree& t = map.tree();
  EXPECT_DOUBLE_EQ(t.getResolution(), kRes);
  // Every occupied voxel lies in the box, within one voxel of its surface seen.
  size_t occupied = 0;
  for (auto it = t.begin_leafs(); it != t.end_leafs(); ++it) {
    if (!t.isNodeOccupied(*it)) continue;
    ++occupied;
    EXPECT_GE(it.getX(), kFront - kRes);
    EXPECT_LE(it.getX(), 1.2 + kRes);
    EXPECT_LE(std::abs(it.getY()), kHalfWidth + kRes);
    EXPECT_GT(it.getZ(), ObstacleMapOptions{}.ground_height - kRes) << "ground-height points are not obstacles";
    EXPECT_LE(it.getZ(), kTop + kRes);
  }
  EXPECT_GT(occupied, 0u);
  // The front face at several heights and across, and the top.
  for (double y : {-0.15, 0.0, 0.15}) {
    for (double z : {0.1, 0.2, 0.35}) EXPECT_EQ(stateAt(t, kFront + 0.01, y, z), 1) << "front face at y " << y << " z " << z;
    EXPECT_EQ(stateAt(t, 1.1, y, kTop + 0.005), 1) << "top at y " << y;
  }
  // Free along the rays in front of the box and above the ground, the ground itself free.
  for (double x : {0.3, 0.6, 0.9}) {
    EXPECT_EQ(stateAt(t, x, 0.0, 0.3), 0) << "in front at x " << x;
    EXPECT_EQ(stateAt(t, x, 0.1, 0.005), 0) << "ground at x " << x;
  }
  // Hidden behind the box: unknown.
  EXPECT_EQ(stateAt(t, 1.5, 0.0, 0.1), -1);
  EXPECT_EQ(stateAt(t, 1.1, 0.0, 0.2), -1) << "inside the box";
}

TEST(ObstacleMap, PointsUpToGroundHeightAreGroundAboveAreObstacles) {
  ObstacleMapOptions o;
  o.ground_height = 0.05;
  ObstacleMap map(o);
  octomap::Pointcloud pc;
  // Ground seen with stereo noise up to kerb height (the city's kerbs are flat lines).
  for (double x = 0.5; x < 1.5; x += 0.01)
    for (double y = -0.2; y < 0.2; y += 0.01) pc.push_back(x, y, 0.049 * (0.5 + 0.5 * std::sin(37 * x + 11 * y)));
  map.insert(pc, kSensor);
  for (auto it = map.tree().begin_leafs(); it != map.tree().end_leafs(); ++it)
    ASSERT_FALSE(map.tree().isNodeOccupied(*it)) << "at " << it.getCoordinate();
  EXPECT_EQ(stateAt(map.tree(), 1.0, 0.0, 0.01), 0);
  // A point 2 cm above the band is an obstacle (inside a voxel, not on its faces).
  octomap::Pointcloud one;
  one.push_back(1.01, 0.31, 0.07);
  map.insert(one, kSensor);
  EXPECT_EQ(stateAt(map.tree(), 1.01, 0.31, 0.07), 1);
}

TEST(ObstacleMap, PointsBeyondMaxRangeOnlyClearTheirRayUpToIt) {
  ObstacleMapOptions o;
  o.max_range = 2.0;
  ObstacleMap map(o);
  octomap::Pointcloud pc;
  pc.push_back(3.0, 0.0, 0.5);  // a wall 3 m ahead at the sensor's height
  map.insert(pc, kSensor);
  EXPECT_EQ(stateAt(map.tree(), 3.0, 0.0, 0.5), -1);
  EXPECT_EQ(stateAt(map.tree(), 1.9, 0.0, 0.5), 0);
  EXPECT_EQ(stateAt(map.tree(), 2.2, 0.0, 0.5), -1);
}

TEST(ObstacleMap, ProjectionMarksTheBoxBetweenTheHeightsFreeGroundAndUnknown) {
  ObstacleMap map;
  map.insert(boxScene(), kSensor);
  const OccupancyGrid g = map.project();
  ASSERT_GT(g.width, 0);
  ASSERT_GT(g.height, 0);
  EXPECT_DOUBLE_EQ(g.resolution, kRes);
  // Cells aligned with the voxels: the origin on a multiple of the resolution.
  EXPECT_NEAR(std::remainder(g.origin_x, kRes), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(g.origin_y, kRes), 0.0, 1e-9);
  // The box's footprint (front row and top) occupied; a cell well off it never.
  for (double y = -0.19; y < 0.19; y += 0.02) {
    EXPECT_EQ(cellAt(g, kFront + 0.01, y), OccupancyGrid::kOccupied) << "front at y " << y;
    EXPECT_EQ(cellAt(g, 1.1, y), OccupancyGrid::kOccupied) << "top at y " << y;
  }
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix)
      if (g.at(ix, iy) == OccupancyGrid::kOccupied) {
        EXPECT_GE(g.cellCentreX(ix), kFront - kRes);
        EXPECT_LE(std::abs(g.cellCentreY(iy)), kHalfWidth + kRes);
      }
  // The ground seen in front: free; behind the box (no voxel at all): outside or unknown.
  EXPECT_EQ(cellAt(g, 0.5, 0.0), OccupancyGrid::kFree);
  EXPECT_EQ(cellAt(g, 0.8, 0.25), OccupancyGrid::kFree);
  const int behind = cellAt(g, 1.3, 0.0);
  EXPECT_TRUE(behind == OccupancyGrid::kUnknown || behind == -2) << behind;

  const auto projected = [](double min_height, double max_height) {
    ObstacleMapOptions o;
    o.projection = {min_height, max_height};
    ObstacleMap m(o);
    m.insert(boxScene(), kSensor);
    return m.project();
  };
  // A band above the box's top: nothing occupied, the box's cells are still known (free).
  const OccupancyGrid high = projected(0.45, 0.7);
  for (int8_t c : high.cells) EXPECT_NE(c, OccupancyGrid::kOccupied);
  // A band below its top edge (robot shorter than the box's top layer only): the front face.
  const OccupancyGrid low = projected(0.05, 0.2);
  EXPECT_EQ(cellAt(low, kFront + 0.01, 0.0), OccupancyGrid::kOccupied);
  EXPECT_NE(cellAt(low, 1.1, 0.0), OccupancyGrid::kOccupied) << "the top (z 0.4) is above the band";
  EXPECT_EQ(ObstacleMap().project().width, 0) << "an empty tree";
}

TEST(ObstacleMap, TheProjectionKeptVoxelByVoxelIsTheTreesLeavesProjected) {
  // Boxes seen from several places, then from where the rays pass through where they stood
  // (moved away: their voxels turn free again), the free space pruned into larger leaves.
  ObstacleMapOptions o;
  o.occupancy_threshold = 0.8;
  ObstacleMap map(o);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double bx = 0, by = 0, top = 0;
  for (int frame = 0; frame < 12; ++frame) {
    octomap::Pointcloud pc;
    if (frame % 3 == 0) bx = 0.8 + 0.6 * u(rng), by = -0.5 + u(rng), top = 0.1 + 0.6 * u(rng);  // seen 3 times
    for (double y = by - 0.15; y < by + 0.15; y += 0.013)
      for (double z = 0.0; z < top; z += 0.013) pc.push_back(bx, y, z);
    for (double x = 0.2; x < 2.5; x += 0.017)
      for (double y = -0.8; y < 0.8; y += 0.017)
        if (std::abs(y - by) > 0.2 || x < bx) pc.push_back(x, y, 0.01);
    const point3d origin(0.1 * frame, 0.2 * std::sin(frame), 0.5);
    map.insert(pc, origin);
    const OccupancyGrid expected = leavesProjected(map.tree(), o.projection), g = map.project();
    ASSERT_EQ(g.width, expected.width) << "frame " << frame;
    ASSERT_EQ(g.height, expected.height);
    EXPECT_DOUBLE_EQ(g.origin_x, expected.origin_x);
    EXPECT_DOUBLE_EQ(g.origin_y, expected.origin_y);
    ASSERT_EQ(g.cells, expected.cells) << "frame " << frame;
  }
  const OccupancyGrid g = map.project();
  EXPECT_GT(std::count(g.cells.begin(), g.cells.end(), OccupancyGrid::kOccupied), 10);  // the last box
  EXPECT_GT(std::count(g.cells.begin(), g.cells.end(), OccupancyGrid::kFree), 1000);
  map.clear();
  EXPECT_EQ(map.project().width, 0);
}

TEST(ObstacleMap, BtFileAndMessagePayloadRoundTrip) {
  ObstacleMap map;
  map.insert(boxScene(), kSensor);
  const std::string path = tempPath("box.bt");
  std::string error;
  ASSERT_TRUE(map.save(path, &error)) << error;
  ObstacleMap back;
  back.load(path);
  EXPECT_DOUBLE_EQ(back.tree().getResolution(), map.tree().getResolution());
  size_t leaves = 0;
  for (auto it = map.tree().begin_leafs(); it != map.tree().end_leafs(); ++it, ++leaves) {
    const octomap::OcTreeNode* n = back.tree().search(it.getKey());
    ASSERT_NE(n, nullptr) << it.getCoordinate();
    EXPECT_EQ(back.tree().isNodeOccupied(n), map.tree().isNodeOccupied(*it)) << it.getCoordinate();
  }
  EXPECT_GT(leaves, 100u);
  EXPECT_EQ(back.project().cells, map.project().cells);

  // The payload is the .bt file's data part (OcTree binary format: a text header, then the
  // bytes of writeBinaryData), and reads back as the same tree.
  const std::vector<int8_t> data = map.binaryData();
  std::ifstream in(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(file.compare(0, 28, "# Octomap OcTree binary file"), 0);
  ASSERT_GT(file.size(), data.size());
  EXPECT_EQ(file.substr(file.size() - data.size()), std::string(data.begin(), data.end()));
  const auto tree = ObstacleMap::fromBinaryData(data, map.tree().getResolution());
  ASSERT_NE(tree, nullptr);
  EXPECT_EQ(tree->size(), back.tree().size());
  std::remove(path.c_str());
}

TEST(ObstacleMap, LoadingWhatIsNotABtFileNamesTheFile) {
  const std::string path = tempPath("not.bt");
  std::ofstream(path) << "P2\n2 2\n255\n0 0 0 0\n";
  ObstacleMap map;
  try {
    map.load(path);
    FAIL() << "no error";
  } catch (const ril_common::InputError& e) {
    EXPECT_EQ(e.source(), path);
  }
  EXPECT_THROW(map.load(tempPath("missing.bt")), ril_common::InputError);
  std::remove(path.c_str());
  ObstacleMapOptions bad;
  bad.resolution = -1.0;
  EXPECT_THROW(ObstacleMap{bad}, std::invalid_argument);
}

TEST(ObstacleMap, InsertionGivesTheTreeOctomapsOwnRayCastingGives) {
  // The expectation: octomap's computeUpdate / computeDiscreteUpdate for the obstacles and for
  // the ground, the ground's end voxels free, occupied winning where a voxel is both.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const bool discretize : {true, false}) {
    ObstacleMapOptions o;
    o.discretize = discretize;
    o.max_range = 2.0;
    ObstacleMap map(o);
    octomap::OcTree expected(o.resolution);
    for (int frame = 0; frame < 4; ++frame) {
      octomap::Pointcloud pc, ground, obstacles;
      for (int i = 0; i < 3000; ++i) {
        // Ground and obstacle points sharing voxels at the height that tells them apart, some
        // beyond the range.
        const double x = 0.3 + 2.4 * u(rng), y = -1.0 + 2.0 * u(rng), z = u(rng) < 0.5 ? 0.04 + 0.02 * u(rng) : 0.6 * u(rng);
        pc.push_back(x, y, z);
        (z <= o.ground_height ? ground : obstacles).push_back(x, y, z);
      }
      const point3d origin(0.05 * frame, 0.0f, 0.5f);
      map.insert(pc, origin);
      octomap::KeySet free, occupied, ground_free, ground_ends;
      if (discretize) {
        expected.computeDiscreteUpdate(obstacles, origin, free, occupied, o.max_range);
        expected.computeDiscreteUpdate(ground, origin, ground_free, ground_ends, o.max_range);
      } else {
        expected.computeUpdate(obstacles, origin, free, occupied, o.max_range);
        expected.computeUpdate(ground, origin, ground_free, ground_ends, o.max_range);
      }
      free.insert(ground_free.begin(), ground_free.end());
      free.insert(ground_ends.begin(), ground_ends.end());
      for (const octomap::OcTreeKey& k : occupied) free.erase(k);
      for (const octomap::OcTreeKey& k : free) expected.updateNode(k, false);
      for (const octomap::OcTreeKey& k : occupied) expected.updateNode(k, true);
    }
    ASSERT_EQ(map.tree().size(), expected.size()) << "discretize " << discretize;
    size_t leaves = 0;
    for (auto it = expected.begin_leafs(); it != expected.end_leafs(); ++it, ++leaves) {
      const octomap::OcTreeNode* n = map.tree().search(it.getKey(), it.getDepth());
      ASSERT_NE(n, nullptr) << it.getCoordinate();
      ASSERT_EQ(n->getLogOdds(), it->getLogOdds()) << it.getCoordinate() << " discretize " << discretize;
    }
    EXPECT_GT(leaves, 1000u);
  }
}

TEST(VoxelKeySet, KeepsEachKeyOnceInTheOrderTheyCameThroughGrowingAndClearing) {
  obstacle_map::VoxelKeySet set;
  std::vector<octomap::OcTreeKey> keys;
  for (int i = 0; i < 5000; ++i) keys.emplace_back(32768 + i % 71, 32768 - i % 13, 32768 + i % 7);
  octomap::KeySet reference;
  std::vector<octomap::OcTreeKey> order;
  for (const octomap::OcTreeKey& k : keys) {
    const bool fresh = reference.insert(k).second;
    EXPECT_EQ(set.insert(k), fresh);
    if (fresh) order.push_back(k);
  }
  EXPECT_EQ(set.keys(), order);
  EXPECT_TRUE(set.contains(keys[17]));
  EXPECT_FALSE(set.contains(octomap::OcTreeKey(1, 2, 3)));
  set.clear();
  EXPECT_EQ(set.size(), 0u);
  EXPECT_FALSE(set.contains(keys[17]));
  EXPECT_TRUE(set.insert(keys[17]));
}

TEST(StereoPoints, DisparityIsTriangulatedAndMovedIntoOdom) {
  ril_common::StereoCamera cam;
  cam.width = 40;
  cam.height = 30;
  cam.fx = 50;
  cam.fy = 40;
  cam.cx = 19.5;
  cam.cy = 14.5;
  cam.baseline = 0.1;
  obstacle_map::StereoOptions o;
  o.stride = 2;
  obstacle_map::StereoPoints stereo(o);
  cv::Mat d(cam.height, cam.width, CV_32F, cv::Scalar(2.5f));  // Z = 50 * 0.1 / 2.5 = 2 m
  d.at<float>(0, 0) = -1.0f;                                      // no match
  d.at<float>(0, 2) = 0.1f;                                       // 50 m: beyond max_depth
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(1, 2, 3);
  const octomap::Pointcloud pc = stereo.points(d, cam, pose);
  EXPECT_EQ(pc.size(), size_t(20 * 15 - 2));
  // Row v = 0 starts at u = 4 (u = 0, 2 dropped); row v = 2 at u = 0.
  auto expectPixel = [&](const point3d& p, double u, double v) {
    EXPECT_NEAR(p.x(), 1 + (u - 19.5) * 2 / 50.0, 1e-5) << u << ", " << v;
    EXPECT_NEAR(p.y(), 2 + (v - 14.5) * 2 / 40.0, 1e-5) << u << ", " << v;
    EXPECT_NEAR(p.z(), 3 + 2.0, 1e-5) << u << ", " << v;
  };
  expectPixel(pc[0], 4, 0);
  expectPixel(pc[18 + 1], 2, 2);
  EXPECT_THROW(stereo.points(cv::Mat(5, 5, CV_32F), cam), std::invalid_argument);
  EXPECT_THROW(stereo.disparity(cv::Mat(5, 5, CV_8UC1), cv::Mat(6, 5, CV_8UC1)), std::invalid_argument);
  o.num_disparities = 20;
  EXPECT_THROW(obstacle_map::StereoPoints{o}, std::invalid_argument);
}

// Ground markings from a camera 0.5 m above flat ground looking straight down (optical x along
// world x, y along -y): a light stripe |y - 0.1| < 0.02 m on grey ground, and a light patch in
// the image's corner whose disparity is 0.3 m nearer than the ground (something standing on
// it). Shot from x = 0 and x = 3 m: the second frame grows the grid and keeps the first.
TEST(GroundMarkings, LightGroundPixelsAreMarkingsWhereTheirRaysMeetTheGround) {
  ril_common::StereoCamera cam;
  cam.width = 320, cam.height = 240, cam.fx = cam.fy = 200, cam.cx = 160, cam.cy = 120, cam.baseline = 0.06;
  const double h = 0.5;
  obstacle_map::GroundMarkings markings;
  for (const double eye_x : {0.0, 3.0}) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
    pose.translation() = Eigen::Vector3d(eye_x, 0, h);
    cv::Mat rgb(cam.height, cam.width, CV_8UC3, cv::Scalar(100, 100, 100));
    cv::Mat disparity(cam.height, cam.width, CV_32F, cv::Scalar(cam.fx * cam.baseline / h));
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const double y = -(v - cam.cy) / cam.fy * h;
        if (std::abs(y - 0.1) < 0.02) rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(230, 230, 230);
        if (u < 40 && v < 40) {
          rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(240, 240, 240);
          disparity.at<float>(v, u) = static_cast<float>(cam.fx * cam.baseline / (h - 0.3));
        }
      }
    const obstacle_map::MarkingStats s = markings.insert(rgb, disparity, cam, pose);
    EXPECT_EQ(s.ground_pixels, size_t(cam.width * cam.height - 40 * 40));
  }
  const OccupancyGrid g = markings.grid();
  int stripe = 0, stripe_marked = 0, beside = 0, beside_marked = 0, corner_marked = 0;
  for (const double eye_x : {0.0, 3.0})
    for (double x = eye_x - 0.3; x <= eye_x + 0.3; x += 0.02)
      for (double y = -0.25; y <= 0.25; y += 0.02) {
        const int c = cellAt(g, x + 0.01, y + 0.01);
        const double cy = std::floor((y + 0.01) / 0.02) * 0.02 + 0.01;  // the cell's centre
        if (std::abs(cy - 0.1) < 0.01) ++stripe, stripe_marked += c == OccupancyGrid::kOccupied;
        if (std::abs(cy - 0.1) > 0.04) ++beside, beside_marked += c != OccupancyGrid::kFree;
      }
  // The corner patch (image u, v < 40: the ground at x - eye in [-0.4, -0.3], y in [0.2, 0.3]
  // behind it): its pixels are not ground, so those cells are not seen.
  for (const double eye_x : {0.0, 3.0})
    for (double x = eye_x - 0.39; x < eye_x - 0.32; x += 0.02)
      for (double y = 0.23; y < 0.29; y += 0.02) corner_marked += cellAt(g, x, y) != OccupancyGrid::kUnknown;
  EXPECT_EQ(stripe_marked, stripe);
  EXPECT_EQ(beside_marked, 0) << "of " << beside;
  EXPECT_EQ(corner_marked, 0);
  EXPECT_EQ(cellAt(g, 1.5, 0.1), OccupancyGrid::kUnknown);  // between the two views
}
