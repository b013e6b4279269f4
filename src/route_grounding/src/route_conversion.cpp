#include "route_grounding/route_conversion.h"

#include <string>

#include "ril_interpreter/format.h"
#include "ril_interpreter/topological_map.h"

namespace route_grounding {

namespace ril = ril_interpreter;

namespace {

std::string symbolName(uint32_t number) { return "LM" + std::to_string(number); }

const ril::LandmarkEntry& entryOf(const ril::SymbolicRoute& route, uint32_t number, const ril::Lexicon& lexicon) {
  return lexicon.landmarks()[route.landmarks[number - 1].entry];
}

// The action's landmarks as the message lists them: each relation's, in order, one entry per
// mention (a symbol named by two relations is listed twice, and the node's conversions then
// find it twice).
std::vector<uint32_t> listedLandmarks(const ril::SymbolicAction& a) {
  std::vector<uint32_t> out;
  for (int r = 0; r < a.relation_count; ++r)
    for (int l = 0; l < a.relations[r].landmark_count; ++l) out.push_back(a.relations[r].landmarks[l]);
  return out;
}

}  // namespace

std::vector<route_follower::RouteAction> followerRoute(const ril::SymbolicRoute& route, const ril::Lexicon& lexicon) {
  std::vector<route_follower::RouteAction> out;
  for (const ril::SymbolicAction& a : route.actions) {
    route_follower::RouteAction action;
    action.segment = int(a.segment);
    action.primitive = ril::toString(a.action);
    action.command = ril::toString(a.command);
    action.script = ril::formatFig4Line(route, a, lexicon);
    const std::vector<uint32_t> listed = listedLandmarks(a);
    for (int r = 0; r < a.relation_count; ++r) {
      const ril::RelationTerm& t = a.relations[r];
      route_follower::RouteRelation relation;
      relation.relation = std::string(t.relation);
      relation.region = std::string(t.region);
      relation.count = int(t.count);
      for (int l = 0; l < t.landmark_count; ++l)
        for (uint32_t number : listed)
          if (number == t.landmarks[l])
            relation.landmarks.push_back({symbolName(number), entryOf(route, number, lexicon).name,
                                          entryOf(route, number, lexicon).definite});
      action.relations.push_back(relation);
    }
    out.push_back(action);
  }
  return out;
}

namespace {

// The topological map's place a landmark symbol is seen from: the source of the first
// relation edge to it ("" if none).
std::string placeOf(const ril::TopologicalMap& map, const std::string& symbol) {
  for (const ril::TopoEdge& e : map.edges)
    if (e.kind == ril::EdgeKind::kRelation && map.nodes[e.target].id == symbol) return map.nodes[e.source].id;
  return "";
}

}  // namespace

landmark_anchoring::RouteContext anchoringRoute(const ril::SymbolicRoute& route, const ril::Lexicon& lexicon) {
  const ril::TopologicalMap map = ril::buildTopologicalMap(route, lexicon);
  landmark_anchoring::RouteContext ctx;
  const auto known = [&](const std::string& id) {
    for (const landmark_anchoring::RouteSymbol& s : ctx.symbols)
      if (s.id == id) return true;
    return false;
  };
  int street = 0;
  for (const ril::SymbolicAction& a : route.actions) {
    const std::vector<uint32_t> listed = listedLandmarks(a);
    std::vector<std::pair<std::string, std::string>> relations;
    for (int r = 0; r < a.relation_count; ++r) relations.emplace_back(std::string(a.relations[r].relation), std::string(a.relations[r].region));
    if (landmark_anchoring::turnsIntoStreet(ril::toString(a.action), relations)) ++street;
    for (int r = 0; r < a.relation_count; ++r) {
      const ril::RelationTerm& t = a.relations[r];
      for (int l = 0; l < t.landmark_count; ++l) {
        const std::string id = symbolName(t.landmarks[l]);
        if (known(id)) continue;
        for (uint32_t number : listed) {
          if (number != t.landmarks[l]) continue;
          const ril::LandmarkEntry& e = entryOf(route, number, lexicon);
          landmark_anchoring::RouteSymbol s;
          s.id = id;
          s.name = e.name;
          if (!landmark_anchoring::featureClassFromString(ril::toString(e.feature_class), &s.feature_class))
            s.feature_class = landmark_anchoring::FeatureClass::kShape;
          s.definite = e.definite;
          s.region = std::string(t.region);
          s.relation = std::string(t.relation);
          s.segment = a.segment;
          s.street = street;
          s.at_start = a.command == ril::Command::kStart;
          s.place = placeOf(map, id);
          ctx.symbols.push_back(s);
        }
      }
    }
  }
  return ctx;
}

std::vector<route_follower::SeenLandmark> followerLandmarks(const landmark_anchoring::AnchorManager& anchors) {
  std::vector<route_follower::SeenLandmark> out;
  for (const landmark_anchoring::Anchor& a : anchors.anchors())
    out.push_back({a.id, a.symbol, a.name, a.definite, a.position.x(), a.position.y(), a.confidence});
  return out;
}

}  // namespace route_grounding
