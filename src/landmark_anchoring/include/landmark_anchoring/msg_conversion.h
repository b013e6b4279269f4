// Translations between anchoring's ROS messages and its core (no state); the camera's messages:
// ril_common/ros/camera_consumer.h.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ril_msgs/Anchor.h>
#include <ril_msgs/Percept.h>
#include <ril_msgs/SymbolicRoute.h>
#include <ril_msgs/TopologicalMap.h>
#include <ros/time.h>

#include <Eigen/Core>
#include <string>

#include "landmark_anchoring/anchoring.h"
#include "landmark_anchoring/recognition.h"

namespace landmark_anchoring {

// The route's landmark symbols in route order, with the region and segment of the action that
// first names them and (from the map, if given) the place they are seen from.
RouteContext routeFromMsgs(const ril_msgs::SymbolicRoute& route, const ril_msgs::TopologicalMap* map);
ril_msgs::Percept toMsg(const Percept& p, const std::string& side);
ril_msgs::Anchor toMsg(const Anchor& a, const AnchorManager& m, const std::string& frame_prefix);
// An anchor's frame: at `p` in `parent`, not rotated.
geometry_msgs::TransformStamped transformMsg(const Eigen::Vector3d& p, const std::string& parent, const std::string& child,
                                             const ros::Time& stamp);

}  // namespace landmark_anchoring
