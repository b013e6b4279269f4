// The shared message conversions: round trips and the grid message's faults.
#include "ril_common/ros/msg_conversion.h"

#include <gtest/gtest.h>

#include <limits>

#include <cmath>
#include <stdexcept>

namespace ril_common {
namespace {

TEST(MsgConversion, PoseRoundTripKeepsTheHeadingOnTheGround) {
  for (double yaw : {0.0, 0.7, -2.5, M_PI}) {
    const Pose2 p{1.25, -0.5, yaw};
    const geometry_msgs::Pose m = poseToMsg(p);
    EXPECT_DOUBLE_EQ(m.position.z, 0.0);
    EXPECT_NEAR(m.orientation.x * m.orientation.x + m.orientation.y * m.orientation.y +
                    m.orientation.z * m.orientation.z + m.orientation.w * m.orientation.w,
                1.0, 1e-12);
    const Pose2 back = poseFromMsg(m);
    EXPECT_DOUBLE_EQ(back.x, p.x);
    EXPECT_DOUBLE_EQ(back.y, p.y);
    EXPECT_NEAR(std::remainder(back.yaw - yaw, 2 * M_PI), 0.0, 1e-12) << yaw;
    const Pose2 flat = poseFromMsg(pose2DToMsg(p));
    EXPECT_EQ(flat.x, p.x);
    EXPECT_EQ(flat.yaw, p.yaw);
  }
}

TEST(MsgConversion, TransformIsARotationEvenWhenItsQuaternionIsOffUnitLength) {
  geometry_msgs::Transform t;
  t.translation.x = 1.5, t.translation.y = -2.0, t.translation.z = 0.25;
  // 0.5 rad about z, the quaternion scaled by 1.01
  t.rotation.z = 1.01 * std::sin(0.25), t.rotation.w = 1.01 * std::cos(0.25);
  const Eigen::Isometry3d pose = isometryFromMsg(t);
  EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(1.5, -2.0, 0.25)));
  EXPECT_NEAR((pose.linear() * pose.linear().transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)), 0.5, 1e-12);
  const Eigen::Vector3d p = pose * Eigen::Vector3d(1, 0, 0);  // a point 1 m ahead
  EXPECT_NEAR(p.x(), 1.5 + std::cos(0.5), 1e-12);
  EXPECT_NEAR(p.y(), -2.0 + std::sin(0.5), 1e-12);
}

TEST(MsgConversion, FootstepsKeepFootTargetAndDuration) {
  std::vector<Footstep> steps(2);
  steps[0] = {Foot::kRight, {0.1, -0.05, 0.2}, 0.6};
  steps[1] = {Foot::kLeft, {0.18, 0.05, 0.3}, 0.7};
  const ril_msgs::FootstepPlan plan = planToMsg(steps, 3, ros::Time(12, 5), "odom");
  EXPECT_EQ(plan.header.frame_id, "odom");
  EXPECT_EQ(plan.header.stamp, ros::Time(12, 5));
  EXPECT_EQ(plan.replace_from, 3);
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[0].foot, ril_msgs::Footstep::RIGHT);
  EXPECT_EQ(plan.steps[1].foot, ril_msgs::Footstep::LEFT);
  for (size_t i = 0; i < steps.size(); ++i) {
    const Footstep back = footstepFromMsg(plan.steps[i]);
    EXPECT_EQ(back.foot, steps[i].foot);
    EXPECT_EQ(back.target.x, steps[i].target.x);
    EXPECT_EQ(back.target.y, steps[i].target.y);
    EXPECT_EQ(back.target.yaw, steps[i].target.yaw);
    EXPECT_EQ(back.duration, steps[i].duration);
  }
  const nav_msgs::Path path = pathToMsg({{0, 0, 0}, {1, 2, 0.5}}, ros::Time(3), "map");
  ASSERT_EQ(path.poses.size(), 2u);
  EXPECT_EQ(path.poses[1].header.frame_id, "map");
  EXPECT_DOUBLE_EQ(path.poses[1].pose.position.y, 2.0);
}

TEST(MsgConversion, GridRoundTripCellForCellAndThresholds) {
  OccupancyGrid g(3, 2, 0.05, -1.0, 2.0);
  g.cells = {OccupancyGrid::kFree, OccupancyGrid::kOccupied, OccupancyGrid::kUnknown,
             OccupancyGrid::kOccupied, OccupancyGrid::kFree, OccupancyGrid::kFree};
  nav_msgs::OccupancyGrid m = gridToMsg(g, "odom", ros::Time(1));
  EXPECT_EQ(m.info.width, 3u);
  EXPECT_EQ(m.info.height, 2u);
  EXPECT_DOUBLE_EQ(m.info.origin.position.x, -1.0);
  const OccupancyGrid back = gridFromMsg(m);
  EXPECT_EQ(back.cells, g.cells);
  EXPECT_EQ(back.width, 3);
  EXPECT_NEAR(back.resolution, 0.05, 1e-7);  // the message's resolution is a float
  m.data = {10, 49, 50, 99, -1, 0};
  EXPECT_EQ(gridFromMsg(m).cells, (std::vector<int8_t>{OccupancyGrid::kFree, OccupancyGrid::kFree,
                                                       OccupancyGrid::kOccupied, OccupancyGrid::kOccupied,
                                                       OccupancyGrid::kUnknown, OccupancyGrid::kFree}));
}

TEST(MsgConversion, GridFaultsNameTheField) {
  nav_msgs::OccupancyGrid m = gridToMsg(OccupancyGrid(2, 2, 0.1, 0, 0), "odom", ros::Time(1));
  const auto why = [](const nav_msgs::OccupancyGrid& msg) {
    try {
      gridFromMsg(msg);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nav_msgs::OccupancyGrid bad = m;
  bad.info.resolution = 0;
  EXPECT_NE(why(bad).find("info.resolution"), std::string::npos);
  bad = m;
  bad.data.pop_back();
  EXPECT_NE(why(bad).find("data has 3 cells"), std::string::npos);
  bad = m;
  bad.info.origin.orientation.z = std::sin(0.25);
  bad.info.origin.orientation.w = std::cos(0.25);
  EXPECT_NE(why(bad).find("rotated"), std::string::npos);
  // Not finite: a planner would size its canvas from them (it crashed on an inf resolution).
  for (const double x : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    bad = m;
    bad.info.resolution = static_cast<float>(x);
    EXPECT_NE(why(bad).find("info.resolution"), std::string::npos) << x;
    bad = m;
    bad.info.origin.position.y = x;
    EXPECT_NE(why(bad).find("info.origin.position"), std::string::npos) << x;
    bad = m;
    bad.info.origin.orientation.w = x;
    EXPECT_NE(why(bad).find("info.origin.orientation"), std::string::npos) << x;
  }
}

TEST(MsgConversion, APoseWithANonFiniteValueOrNoQuaternionIsNotValid) {
  geometry_msgs::Pose pose;
  pose.orientation.w = 1;
  EXPECT_TRUE(isValidPose(pose));
  geometry_msgs::Pose bad = pose;
  bad.position.y = std::nan("");
  EXPECT_FALSE(isValidPose(bad));
  bad = pose;
  bad.orientation.z = INFINITY;
  EXPECT_FALSE(isValidPose(bad));
  bad = pose;
  bad.orientation.w = 0;  // a default message's
  EXPECT_FALSE(isValidPose(bad));
  geometry_msgs::Pose2D flat;
  EXPECT_TRUE(isValidPose(flat));
  flat.theta = -INFINITY;
  EXPECT_FALSE(isValidPose(flat));
}

}  // namespace
}  // namespace ril_common
