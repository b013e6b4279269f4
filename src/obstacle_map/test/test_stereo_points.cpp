// Stereo points on the simulator's rendering of the city (its renderer, the sim_node camera
// defaults) against the world's geometry: the view of the barrier O1 from its street, and
// the OctoMap built from that one frame holding the barrier where the world file has it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "city_views.h"
#include "obstacle_map/ground_markings.h"
#include "obstacle_map/obstacle_map.h"
#include "obstacle_map/stereo_points.h"

namespace la = landmark_anchoring;
namespace om = obstacle_map;

namespace {

// Eyes 1.5 m before the barrier's west face, on its centre line, looking east and a little down.
Eigen::Isometry3d o1View(const ode_humanoid_sim::Obstacle& o1) {
  return la::testing::heading(o1.bounds.min().x() - 1.5, o1.bounds.center().y(), 0.0, 0.15);
}

}  // namespace

TEST(StereoPointsOnTheCity, DepthOfMatchedPixelsIsTheGeometrysWithinHalfAPixelOfDisparity) {
  const ode_humanoid_sim::Obstacle* o1 = la::testing::city().obstacle("O1");
  ASSERT_NE(o1, nullptr);
  la::testing::CityCamera camera;
  const Eigen::Isometry3d pose = o1View(*o1);
  const la::StereoFrame f = camera.shoot(pose);
  const ril_common::StereoCamera& cam = f.camera;
  const om::StereoPoints stereo;
  const cv::Mat d = stereo.disparity(f.left, f.right);
  const la::testing::Judge judge;
  size_t truth = 0, matched = 0, within = 0;
  for (int v = 0; v < cam.height; v += 2)
    for (int u = 0; u < cam.width; u += 2) {
      const la::testing::Hit h = judge.cast(pose, f.camera, u, v);
      const Eigen::Vector3d ray((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      if (!h.valid() || h.range / ray.norm() > 3.0 || u < stereo.options().num_disparities) continue;
      const double z_true = h.range / ray.norm();
      ++truth;
      if (!(d.at<float>(v, u) > 0)) continue;
      ++matched;
      // Half a pixel of disparity error at the true depth: dZ = Z^2 / (fx b) * 0.5.
      const double z = cam.fx * cam.baseline / d.at<float>(v, u);
      within += std::abs(z - z_true) <= z_true * z_true / (cam.fx * cam.baseline) * 0.5;
    }
  ASSERT_GT(truth, 1000u);
  EXPECT_GT(double(matched) / truth, 0.7) << matched << " of " << truth;
  EXPECT_GT(double(within) / matched, 0.9) << within << " of " << matched;
}

TEST(StereoPointsOnTheCity, OneFrameOfTheBarrierGivesItsOccupiedVoxelsAndTheStreetInFrontFree) {
  const ode_humanoid_sim::Obstacle* o1 = la::testing::city().obstacle("O1");
  ASSERT_NE(o1, nullptr);
  la::testing::CityCamera camera;
  const Eigen::Isometry3d pose = o1View(*o1);
  const la::StereoFrame f = camera.shoot(pose);
  const om::StereoPoints stereo;
  om::ObstacleMap map;
  const Eigen::Vector3d eye = pose.translation();
  map.insert(stereo.points(stereo.disparity(f.left, f.right), f.camera, pose),
             octomap::point3d(eye.x(), eye.y(), eye.z()));
  const double r = map.tree().getResolution();
  // Occupied voxels within the street's width around the barrier (x up to its far side): 95 %
  // in its box grown by 2 voxels, 97 % in it grown by the depth error of a 1 px disparity error
  // (Z^2 / (fx b) at 1.5 m: 0.12 m, 6 voxels); its west face covered. (The rest: the barrier's
  // diagonal stripes matched one period off, 0.9 m nearer; known weakness, README.)
  const Eigen::AlignedBox3d box = o1->bounds;
  Eigen::AlignedBox3d near_box(Eigen::Vector3d(box.min().x() - 1.0, box.min().y() - 0.2, 0.0),
                               Eigen::Vector3d(box.max().x(), box.max().y(), 1.0));
  Eigen::AlignedBox3d grown(box.min() - Eigen::Vector3d::Constant(2 * r), box.max() + Eigen::Vector3d::Constant(2 * r));
  const double one_px = 1.5 * 1.5 / (f.camera.fx * f.camera.baseline);
  Eigen::AlignedBox3d wide(box.min() - Eigen::Vector3d::Constant(one_px), box.max() + Eigen::Vector3d::Constant(one_px));
  size_t occupied = 0, outside = 0, far = 0;
  for (auto it = map.tree().begin_leafs(); it != map.tree().end_leafs(); ++it) {
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    if (!map.tree().isNodeOccupied(*it) || !near_box.contains(c)) continue;
    ++occupied;
    outside += !grown.contains(c);
    far += !wide.contains(c);
  }
  EXPECT_GT(occupied, 100u);
  EXPECT_LE(outside, occupied / 20) << outside << " of " << occupied << " occupied voxels off the barrier";
  EXPECT_LE(far, occupied * 3 / 100) << far << " of " << occupied << " occupied voxels far off the barrier";
  const ril_common::OccupancyGrid g = map.project();
  auto cell = [&](double x, double y) {
    const int ix = static_cast<int>(std::floor((x - g.origin_x) / g.resolution));
    const int iy = static_cast<int>(std::floor((y - g.origin_y) / g.resolution));
    return g.contains(ix, iy) ? g.at(ix, iy) : ril_common::OccupancyGrid::kUnknown;
  };
  int face = 0, face_cells = 0;
  for (double y = box.min().y() + r; y < box.max().y() - r; y += r, ++face_cells) {
    bool hit = false;
    for (double x = box.min().x() - 2 * r; x <= box.min().x() + 2 * r; x += r) hit |= cell(x, y) == ril_common::OccupancyGrid::kOccupied;
    face += hit;
  }
  EXPECT_GE(face, face_cells * 9 / 10) << face << " of " << face_cells << " cells along the west face";
  // The street between the eyes' ground view and the barrier: free.
  int free_cells = 0, cells = 0;
  for (double x = box.min().x() - 0.7; x < box.min().x() - 3 * r; x += r)
    for (double y = box.min().y(); y < box.max().y(); y += r, ++cells) free_cells += cell(x, y) == ril_common::OccupancyGrid::kFree;
  EXPECT_GE(free_cells, cells * 9 / 10) << free_cells << " of " << cells;
}

// The kerb lines of the street y = 0 between I(0,0) and I(1,0), seen from its middle looking
// east and down as the robot's cameras do: the marking cells lie on the world's kerb boxes,
// and both lines are there along the block.
TEST(GroundMarkingsOnTheCity, KerbLinesAreMarkingsWhereTheWorldHasThem) {
  const ode_humanoid_sim::WorldModel& w = la::testing::city();
  const double P = w.pitch(), W = w.streetWidth();
  std::vector<Eigen::AlignedBox2d> kerbs;
  for (const char* side : {"s", "n"}) {
    const ode_humanoid_sim::SceneBox* b = la::testing::sceneBox(w, std::string("streets/link/kerb_y0_01_") + side);
    ASSERT_NE(b, nullptr) << side;
    const Eigen::Vector2d c = b->pose.translation().head<2>(), half = b->size.head<2>() / 2;
    kerbs.emplace_back(c - half, c + half);
  }
  la::testing::CityCamera camera;
  const Eigen::Isometry3d pose = la::testing::heading(0.1 * P, 0.0, 0.0, 0.35);
  const la::StereoFrame f = camera.shoot(pose);
  const om::StereoPoints stereo;
  om::GroundMarkings markings;
  const om::MarkingStats s = markings.insert(f.left, stereo.disparity(f.left, f.right), f.camera, pose);
  EXPECT_GT(s.marking_pixels, 200u);
  const ril_common::OccupancyGrid g = markings.grid();
  const double r = g.resolution;
  const auto nearKerb = [&](double x, double y, const Eigen::AlignedBox2d& k) {
    return k.exteriorDistance(Eigen::Vector2d(x, y)) <= r;
  };
  // Between the crossroads patches (their white rings are markings too).
  size_t on_block = 0, on_kerbs = 0;
  // Per kerb, 0.1 m bins along the last 0.5 m before the next crossroads (nearer, the left
  // image's first num_disparities columns, which have no disparity, hold the north kerb).
  const double from = P - W / 2 - 0.5;
  std::vector<int> covered(2 * 5, 0);
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix) {
      const double x = g.cellCentreX(ix), y = g.cellCentreY(iy);
      if (g.at(ix, iy) != ril_common::OccupancyGrid::kOccupied || x < W / 2 + r || x > P - W / 2 - r) continue;
      ++on_block;
      for (int k = 0; k < 2; ++k)
        if (nearKerb(x, y, kerbs[k])) {
          ++on_kerbs;
          const int bin = static_cast<int>(std::floor((x - from) / 0.1));
          if (bin >= 0 && bin < 5) covered[k * 5 + bin] = 1;
        }
    }
  EXPECT_GT(on_block, 40u);
  EXPECT_GE(on_kerbs, on_block * 9 / 10) << on_kerbs << " of " << on_block << " marking cells on the kerb lines";
  for (int k = 0; k < 2; ++k) {
    const int n = std::accumulate(covered.begin() + k * 5, covered.begin() + (k + 1) * 5, 0);
    EXPECT_EQ(n, 5) << "kerb " << (k ? "north" : "south") << ": " << n << " of 5 bins";
  }
}
