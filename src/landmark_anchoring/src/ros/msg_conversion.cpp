#include "landmark_anchoring/msg_conversion.h"

namespace landmark_anchoring {
namespace {

std::vector<std::string> qualityNames() {
  std::vector<std::string> out;
  for (int i = 0; i < kQualityCount; ++i) out.push_back(qualityName(i));
  return out;
}

template <typename Array>
void fill3(const Eigen::Vector3d& v, Array& a) {
  for (int i = 0; i < 3; ++i) a[i] = v[i];
}
template <typename Array>
void fill9(const Eigen::Matrix3d& m, Array& a) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a[r * 3 + c] = m(r, c);
}

}  // namespace

geometry_msgs::TransformStamped transformMsg(const Eigen::Vector3d& p, const std::string& parent, const std::string& child,
                                             const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.translation.x = p.x();
  t.transform.translation.y = p.y();
  t.transform.translation.z = p.z();
  t.transform.rotation.w = 1.0;
  return t;
}

RouteContext routeFromMsgs(const ril_msgs::SymbolicRoute& route, const ril_msgs::TopologicalMap* map) {
  RouteContext ctx;
  int street = 0;
  for (const ril_msgs::SymbolicAction& a : route.actions) {
    std::vector<std::pair<std::string, std::string>> relations;
    for (const ril_msgs::SpatialRelation& rel : a.relations) relations.emplace_back(rel.relation, rel.region);
    if (turnsIntoStreet(a.action, relations)) ++street;
    for (const ril_msgs::SpatialRelation& rel : a.relations) {
      for (const std::string& id : rel.landmark_ids) {
        bool known = false;
        for (const RouteSymbol& s : ctx.symbols) known |= s.id == id;
        if (known) continue;
        for (const ril_msgs::LandmarkRef& l : a.landmarks) {
          if (l.id != id) continue;
          RouteSymbol s;
          s.id = id;
          s.name = l.name;
          if (!featureClassFromString(l.feature_class, &s.feature_class)) s.feature_class = FeatureClass::kShape;
          s.definite = l.definite;
          s.region = rel.region;
          s.relation = rel.relation;
          s.segment = a.segment;
          s.street = street;
          s.at_start = a.command == "START";
          if (map)
            for (const ril_msgs::TopologicalEdge& e : map->edges)
              if (e.kind == ril_msgs::TopologicalEdge::RELATION && e.target == id) {
                s.place = e.source;
                break;
              }
          ctx.symbols.push_back(s);
        }
      }
    }
  }
  return ctx;
}

ril_msgs::Percept toMsg(const Percept& p, const std::string& side) {
  ril_msgs::Percept m;
  m.name = p.name;
  m.feature_class = toString(p.feature_class);
  m.definite = p.definite;
  m.weak = p.weak;
  m.confidence = p.confidence;
  m.runner_up = p.runner_up;
  m.runner_up_confidence = p.runner_up_confidence;
  m.x = p.roi.x;
  m.y = p.roi.y;
  m.width = p.roi.width;
  m.height = p.roi.height;
  m.u = p.pixel.x;
  m.v = p.pixel.y;
  m.truncated = p.truncated;
  m.quality_names = qualityNames();
  m.knoxel.assign(p.knoxel.q.begin(), p.knoxel.q.end());
  m.localised = p.localised;
  fill3(p.position, m.position);
  fill9(p.covariance, m.covariance);
  m.distance = p.distance;
  m.bearing = p.bearing;
  m.side = side;
  m.stereo_points = p.stereo_points;
  return m;
}

ril_msgs::Anchor toMsg(const Anchor& a, const AnchorManager& mgr, const std::string& prefix) {
  ril_msgs::Anchor m;
  m.id = a.id;
  m.frame_id = prefix + std::to_string(a.id);
  m.symbol = a.symbol;
  m.name = a.name;
  m.feature_class = toString(a.feature_class);
  m.definite = a.definite;
  m.state = static_cast<uint8_t>(a.state);
  fill3(a.position, m.position);
  fill9(a.covariance, m.covariance);
  m.confidence = a.confidence;
  m.choice_confidence = a.choice_confidence;
  m.note = a.note;
  m.quality_names = qualityNames();
  m.signature.assign(a.signature.q.begin(), a.signature.q.end());
  m.first_seen = ros::Time(a.first_seen);
  m.last_seen = ros::Time(a.last_seen);
  m.observations = static_cast<uint32_t>(a.observations);
  m.times_lost = static_cast<uint32_t>(a.times_lost);
  m.times_reacquired = static_cast<uint32_t>(a.times_reacquired);
  m.side = mgr.sideOf(a.side_bearing);
  m.bearing = a.side_bearing;
  m.percept = toMsg(a.percept, mgr.sideOf(mgr.bearingOf(a.percept.position)));
  return m;
}

}  // namespace landmark_anchoring
