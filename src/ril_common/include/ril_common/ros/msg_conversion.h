// Translations between ROS messages and the shared core types (no state): ground poses,
// footsteps and plans, occupancy grids. Each package's own messages have their own
// msg_conversion.h; these are the ones several packages share.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ril_msgs/Footstep.h>
#include <ril_msgs/FootstepPlan.h>
#include <ros/time.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ril_common/footsteps.h"
#include "ril_common/grid_map.h"

namespace ril_common {

// A transform's pose (tf2_eigen's fields), its rotation normalised: tf2::transformToEigen keeps
// a quaternion as it comes, and one off unit length (a bag, another publisher) would scale.
Eigen::Isometry3d isometryFromMsg(const geometry_msgs::Transform& transform);

Pose2 poseFromMsg(const geometry_msgs::Pose& pose);  // its heading: the yaw of its orientation
// Every coordinate finite and the orientation a quaternion of non-zero length: a pose the
// nodes take (a NaN from another publisher or a bag would spread through every estimate).
bool isValidPose(const geometry_msgs::Pose& pose);
bool isValidPose(const geometry_msgs::Pose2D& pose);  // every coordinate finite
Pose2 poseFromMsg(const geometry_msgs::Pose2D& pose);
geometry_msgs::Pose poseToMsg(const Pose2& pose);  // on the ground, heading yaw
geometry_msgs::Pose2D pose2DToMsg(const Pose2& pose);

// A footstep message's foot: LEFT unless it says RIGHT (the caller refuses foot > RIGHT).
Footstep footstepFromMsg(const ril_msgs::Footstep& msg);
ril_msgs::Footstep footstepToMsg(const Footstep& step);
ril_msgs::FootstepPlan planToMsg(const std::vector<Footstep>& steps, int replace_from, const ros::Time& stamp,
                                 const std::string& frame);
nav_msgs::Path pathToMsg(const std::vector<Pose2>& path, const ros::Time& stamp, const std::string& frame);

// Throws std::invalid_argument naming the field at fault (size, resolution, a rotated origin).
// Cells: unknown below 0, occupied from 50, free otherwise.
OccupancyGrid gridFromMsg(const nav_msgs::OccupancyGrid& msg);
nav_msgs::OccupancyGrid gridToMsg(const OccupancyGrid& grid, const std::string& frame, const ros::Time& stamp);

}  // namespace ril_common
