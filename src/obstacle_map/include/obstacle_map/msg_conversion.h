// Translation of the obstacle model into ROS messages (no state). The grids and the camera's
// messages: ril_common/ros/msg_conversion.h and ril_common/ros/camera_consumer.h.
#pragma once

#include <ril_msgs/Octomap.h>
#include <ros/time.h>

#include <string>

#include "obstacle_map/obstacle_map.h"

namespace obstacle_map {

// The OctoMap as a binary octomap_msgs-style message (its tree type, resolution and data).
ril_msgs::Octomap toMsg(const ObstacleMap& map, const std::string& frame, const ros::Time& stamp);

}  // namespace obstacle_map
