#include "ril_common/ros/msg_conversion.h"

#include <geometry_msgs/PoseStamped.h>
#include <tf2/utils.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cmath>
#include <stdexcept>

namespace ril_common {

Eigen::Isometry3d isometryFromMsg(const geometry_msgs::Transform& transform) {
  Eigen::Quaterniond rotation;
  Eigen::Vector3d translation;
  tf2::fromMsg(transform.rotation, rotation);
  tf2::fromMsg(transform.translation, translation);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = rotation.normalized().toRotationMatrix();
  out.translation() = translation;
  return out;
}

Pose2 poseFromMsg(const geometry_msgs::Pose& pose) {
  return {pose.position.x, pose.position.y, tf2::getYaw(pose.orientation)};
}

Pose2 poseFromMsg(const geometry_msgs::Pose2D& pose) { return {pose.x, pose.y, pose.theta}; }

bool isValidPose(const geometry_msgs::Pose& pose) {
  const auto& p = pose.position;
  const auto& q = pose.orientation;
  for (double v : {p.x, p.y, p.z, q.x, q.y, q.z, q.w})
    if (!std::isfinite(v)) return false;
  return q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w > 1e-6;
}

bool isValidPose(const geometry_msgs::Pose2D& pose) {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta);
}

geometry_msgs::Pose poseToMsg(const Pose2& p) {
  geometry_msgs::Pose pose;
  pose.position.x = p.x;
  pose.position.y = p.y;
  pose.orientation.z = std::sin(p.yaw / 2);
  pose.orientation.w = std::cos(p.yaw / 2);
  return pose;
}

geometry_msgs::Pose2D pose2DToMsg(const Pose2& p) {
  geometry_msgs::Pose2D m;
  m.x = p.x, m.y = p.y, m.theta = p.yaw;
  return m;
}

Footstep footstepFromMsg(const ril_msgs::Footstep& f) {
  Footstep step;
  step.foot = f.foot == ril_msgs::Footstep::RIGHT ? Foot::kRight : Foot::kLeft;
  step.target = {f.x, f.y, f.yaw};
  step.duration = f.duration;
  return step;
}

ril_msgs::Footstep footstepToMsg(const Footstep& s) {
  ril_msgs::Footstep f;
  f.foot = s.foot == Foot::kLeft ? ril_msgs::Footstep::LEFT : ril_msgs::Footstep::RIGHT;
  f.x = s.target.x;
  f.y = s.target.y;
  f.yaw = s.target.yaw;
  f.duration = s.duration;
  return f;
}

ril_msgs::FootstepPlan planToMsg(const std::vector<Footstep>& steps, int replace_from, const ros::Time& stamp,
                                 const std::string& frame) {
  ril_msgs::FootstepPlan msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.replace_from = replace_from;
  for (const Footstep& s : steps) msg.steps.push_back(footstepToMsg(s));
  return msg;
}

nav_msgs::Path pathToMsg(const std::vector<Pose2>& path, const ros::Time& stamp, const std::string& frame) {
  nav_msgs::Path msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  for (const Pose2& p : path) {
    geometry_msgs::PoseStamped pose;
    pose.header = msg.header;
    pose.pose = poseToMsg(p);
    msg.poses.push_back(pose);
  }
  return msg;
}

OccupancyGrid gridFromMsg(const nav_msgs::OccupancyGrid& msg) {
  const auto& info = msg.info;
  if (!(info.resolution > 0) || !std::isfinite(info.resolution))
    throw std::invalid_argument("info.resolution must be finite and > 0");
  if (msg.data.size() != size_t(info.width) * info.height)
    throw std::invalid_argument("data has " + std::to_string(msg.data.size()) + " cells, info.width x info.height is " +
                                std::to_string(size_t(info.width) * info.height));
  if (!std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y))
    throw std::invalid_argument("info.origin.position must be finite");
  const auto& q = info.origin.orientation;
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w))
    throw std::invalid_argument("info.origin.orientation must be finite");
  if (std::abs(tf2::getYaw(info.origin.orientation)) > 1e-6)
    throw std::invalid_argument("info.origin is rotated; expected a grid aligned with its frame");
  OccupancyGrid grid(int(info.width), int(info.height), info.resolution, info.origin.position.x, info.origin.position.y);
  for (size_t i = 0; i < msg.data.size(); ++i)
    grid.cells[i] = msg.data[i] < 0 ? OccupancyGrid::kUnknown
                                     : (msg.data[i] >= 50 ? OccupancyGrid::kOccupied : OccupancyGrid::kFree);
  return grid;
}

nav_msgs::OccupancyGrid gridToMsg(const OccupancyGrid& g, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.info.map_load_time = stamp;
  m.info.resolution = static_cast<float>(g.resolution);
  m.info.width = static_cast<uint32_t>(g.width);
  m.info.height = static_cast<uint32_t>(g.height);
  m.info.origin.position.x = g.origin_x;
  m.info.origin.position.y = g.origin_y;
  m.info.origin.orientation.w = 1.0;
  m.data = g.cells;  // the same layout: row-major from the lowest y
  return m;
}

}  // namespace ril_common
