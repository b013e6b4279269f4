// Translations between the follower's ROS messages and its core (no state): the interpreted
// route's actions and the anchors seen.
#pragma once

#include <ril_msgs/Anchors.h>
#include <ril_msgs/SymbolicRoute.h>

#include <vector>

#include "route_follower/route_follower.h"

namespace route_follower {

std::vector<RouteAction> routeFromMsg(const ril_msgs::SymbolicRoute& route);
std::vector<SeenLandmark> landmarksFromMsg(const ril_msgs::Anchors& anchors);

}  // namespace route_follower
