#include "route_follower/msg_conversion.h"

namespace route_follower {

std::vector<RouteAction> routeFromMsg(const ril_msgs::SymbolicRoute& route) {
  std::vector<RouteAction> out;
  for (const ril_msgs::SymbolicAction& a : route.actions) {
    RouteAction action;
    action.segment = int(a.segment);
    action.primitive = a.action;
    action.command = a.command;
    action.script = a.script;
    for (const ril_msgs::SpatialRelation& r : a.relations) {
      RouteRelation relation;
      relation.relation = r.relation;
      relation.region = r.region;
      relation.count = int(r.count);
      for (const std::string& id : r.landmark_ids)
        for (const ril_msgs::LandmarkRef& l : a.landmarks)
          if (l.id == id) relation.landmarks.push_back({l.id, l.name, bool(l.definite)});
      action.relations.push_back(relation);
    }
    out.push_back(action);
  }
  return out;
}

std::vector<SeenLandmark> landmarksFromMsg(const ril_msgs::Anchors& anchors) {
  std::vector<SeenLandmark> out;
  for (const ril_msgs::Anchor& a : anchors.anchors)
    out.push_back({a.id, a.symbol, a.name, bool(a.definite), a.position[0], a.position[1], a.confidence});
  return out;
}

}  // namespace route_follower
