// The viewpoint gate: which camera poses bring a new view, and what that does to a false
// point that moves with the camera (as stereo's periodic mismatches do) against a real one.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "obstacle_map/obstacle_map.h"
#include "obstacle_map/viewpoint_gate.h"

using obstacle_map::ViewpointGate;
using obstacle_map::ViewpointOptions;

namespace {

Eigen::Isometry3d pose(double x, double yaw) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translate(Eigen::Vector3d(x, 0, 0.5)).rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

}  // namespace

TEST(ViewpointGate, AcceptsAPoseThatMovedOrTurnedEnoughFromTheLastAccepted) {
  ViewpointOptions o;
  o.min_distance = 0.05;
  o.min_angle = 0.05;
  ViewpointGate gate(o);
  EXPECT_TRUE(gate.accept(pose(0, 0))) << "the first";
  EXPECT_FALSE(gate.accept(pose(0, 0))) << "the same";
  EXPECT_FALSE(gate.accept(pose(0.04, 0)));
  EXPECT_FALSE(gate.accept(pose(0.03, 0.04)));
  EXPECT_TRUE(gate.accept(pose(0.06, 0)));
  EXPECT_FALSE(gate.accept(pose(0.06, 0.03)));
  EXPECT_TRUE(gate.accept(pose(0.06, -0.06))) << "turned from the last accepted";
  // Creeping 1.2 cm a frame: every fifth frame is a new view, measured from the last accepted.
  int accepted = 0;
  for (int i = 1; i <= 50; ++i) accepted += gate.accept(pose(0.06 + 0.012 * i, -0.06));
  EXPECT_EQ(accepted, 10);
  gate.reset();
  EXPECT_TRUE(gate.accept(pose(0.5, -0.06))) << "after a reset, the first again";
}

TEST(ViewpointGate, WithoutThresholdsEveryFrameIsANewView) {
  ViewpointGate gate(ViewpointOptions{0.0, 0.0});
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(gate.accept(pose(0, 0)));
}

TEST(ViewpointGate, RefusesNegativeOrInfiniteThresholds) {
  EXPECT_THROW(ViewpointGate(ViewpointOptions{-0.01, 0.05}), std::invalid_argument);
  EXPECT_THROW(ViewpointGate(ViewpointOptions{0.05, std::nan("")}), std::invalid_argument);
}

// A robot creeping forward 1 cm a frame sees a real point 2 m ahead and a false one that keeps
// 0.45 m to the left of its camera and 0.1 m above it. Every frame inserted, the false point's voxels are hit frame
// after frame and become obstacles at the route demo's threshold (0.8: two hits more than
// misses); inserted at new views only, the false point never hits one voxel twice, the real one
// is confirmed all the same.
TEST(ViewpointGate, AFalsePointThatMovesWithTheCameraMakesNoObstacleAtNewViewsOnly) {
  obstacle_map::ObstacleMapOptions mo;
  mo.occupancy_threshold = 0.8;
  const auto occupiedFalseVoxels = [&](ViewpointOptions vo, bool* real_occupied) {
    obstacle_map::ObstacleMap map(mo);
    ViewpointGate gate(vo);
    for (int i = 0; i < 60; ++i) {
      const double x = 0.01 * i;
      if (!gate.accept(pose(x, 0))) continue;
      octomap::Pointcloud pc;
      pc.push_back(2.0f, 0.0f, 0.3f);
      pc.push_back(float(x), 0.45f, 0.6f);
      map.insert(pc, octomap::point3d(float(x), 0.0f, 0.5f));
    }
    int n = 0;
    for (double x = 0.0; x < 0.6; x += 0.02) {
      const octomap::OcTreeNode* node = map.tree().search(x + 0.01, 0.45, 0.6);
      n += node && map.tree().isNodeOccupied(node);
    }
    const octomap::OcTreeNode* real = map.tree().search(2.0, 0.0, 0.3);
    *real_occupied = real && map.tree().isNodeOccupied(real);
    return n;
  };
  bool real = false;
  EXPECT_GT(occupiedFalseVoxels({0.0, 0.0}, &real), 5) << "every frame";
  EXPECT_TRUE(real);
  EXPECT_EQ(occupiedFalseVoxels({0.05, 0.05}, &real), 0) << "new views only";
  EXPECT_TRUE(real);
}
