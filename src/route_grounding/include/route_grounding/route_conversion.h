// The interpreter's symbolic route (ril_interpreter::SymbolicRoute, core types) as the route
// follower and the anchoring take it, and the anchors as the follower takes them, ROS-free,
// for the grounding harness.
//
// The ROS nodes get the route as ril_msgs::SymbolicRoute (ril_interpreter::toMsg) and convert
// it with route_follower::routeFromMsg and landmark_anchoring::routeFromMsgs, and the anchors
// as ril_msgs::Anchors (landmark_anchoring::toMsg, route_follower::landmarksFromMsg). Those
// work on the message types, which the ROS-free harness cannot hold, so this is one conversion
// from the core types that gives the same result; grounding_harness_test checks that it does,
// on generated routes, against the nodes' own conversions.
#pragma once

#include <vector>

#include "route_follower/route_follower.h"
#include "landmark_anchoring/anchoring.h"
#include "ril_interpreter/lexicon.h"
#include "ril_interpreter/route.h"

namespace route_grounding {

// As routeFromMsg(toMsg(route, lexicon)): one RouteAction per symbolic action.
std::vector<route_follower::RouteAction> followerRoute(const ril_interpreter::SymbolicRoute& route,
                                                         const ril_interpreter::Lexicon& lexicon);

// As routeFromMsgs(toMsg(route), &toMsg(buildTopologicalMap(route))): the route's landmark
// symbols in order of first mention, with the region, relation and segment of that mention and
// the topological map's place they are seen from.
landmark_anchoring::RouteContext anchoringRoute(const ril_interpreter::SymbolicRoute& route,
                                                const ril_interpreter::Lexicon& lexicon);

// As landmarksFromMsg(Anchors of every anchor): what the follower knows of each anchor.
std::vector<route_follower::SeenLandmark> followerLandmarks(const landmark_anchoring::AnchorManager& anchors);

}  // namespace route_grounding
