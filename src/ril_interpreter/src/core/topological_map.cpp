#include "ril_interpreter/topological_map.h"

#include <string>

namespace ril_interpreter {
namespace {

class MapBuilder {
 public:
  MapBuilder(const SymbolicRoute& route, const Lexicon& lexicon)
      : route_(route), lex_(lexicon), landmark_nodes_(route.landmarks.size() + 1, kNone) {}

  TopologicalMap build() {
    if (route_.actions.empty()) return map_;
    current_ = addPlace(NodeKind::kStart, route_.actions.front().segment, "start");
    for (uint32_t k = 0; k < route_.actions.size(); ++k) {
      const SymbolicAction& a = route_.actions[k];
      if (a.action == Action::kGo || a.action == Action::kChOrient) {
        if (a.action == Action::kChOrient && !pendingHasGo() &&
            map_.nodes[current_].kind == NodeKind::kPlace)
          map_.nodes[current_].kind = NodeKind::kDecision;
        pending_.push_back(k);
        if (a.action == Action::kGo && reachesLandmark(a)) {
          arrive(NodeKind::kPlace, a.segment, "end of " + a.variableName());
          relate(a);
        }
        continue;
      }
      if (k == 0) {  // the start position itself
        relate(a);
        continue;
      }
      arrive(a.command == Command::kStop ? NodeKind::kGoal : NodeKind::kPlace, a.segment,
             a.variableName());
      relate(a);
    }
    if (!pending_.empty()) arrive(NodeKind::kGoal, route_.actions.back().segment, "end");
    bool has_goal = false;
    for (const TopoNode& n : map_.nodes) has_goal |= n.kind == NodeKind::kGoal;
    if (!has_goal && current_ != 0) map_.nodes[current_].kind = NodeKind::kGoal;
    return map_;
  }

 private:
  static constexpr size_t kNone = static_cast<size_t>(-1);

  bool pendingHasGo() const {
    for (uint32_t k : pending_)
      if (route_.actions[k].action == Action::kGo) return true;
    return false;
  }

  static bool reachesLandmark(const SymbolicAction& a) {
    for (int r = 0; r < a.relation_count; ++r)
      if (a.relations[r].relation_class == RelationClass::kGoal && a.relations[r].landmark_count > 0)
        return true;
    return false;
  }

  size_t addPlace(NodeKind kind, uint32_t segment, const std::string& what) {
    const std::string id = "P" + std::to_string(++places_);
    map_.nodes.push_back({id, kind, id + "\n" + what, segment, 0});
    return map_.nodes.size() - 1;
  }

  // A new place reached by the pending actions.
  void arrive(NodeKind kind, uint32_t segment, const std::string& what) {
    const size_t place = addPlace(kind, segment, what);
    TopoEdge edge;
    edge.source = current_;
    edge.target = place;
    edge.kind = EdgeKind::kRoute;
    edge.segment = segment;
    edge.actions = pending_;
    for (uint32_t k : pending_) {
      const SymbolicAction& a = route_.actions[k];
      if (a.direction < 0) continue;
      if (!edge.direction.empty()) edge.direction += ",";
      edge.direction += lex_.directions()[a.direction];
    }
    if (edge.direction.empty()) edge.direction = "FORWARD";
    map_.edges.push_back(std::move(edge));
    pending_.clear();
    current_ = place;
  }

  void relate(const SymbolicAction& a) {
    for (int r = 0; r < a.relation_count; ++r) {
      const RelationTerm& t = a.relations[r];
      for (int l = 0; l < t.landmark_count; ++l) {
        TopoEdge edge;
        edge.source = current_;
        edge.target = landmarkNode(t.landmarks[l]);
        edge.kind = EdgeKind::kRelation;
        edge.direction = std::string(t.region);
        edge.relation = std::string(t.relation);
        edge.segment = a.segment;
        map_.edges.push_back(std::move(edge));
      }
    }
  }

  size_t landmarkNode(uint32_t symbol) {
    if (landmark_nodes_[symbol] != kNone) return landmark_nodes_[symbol];
    const LandmarkEntry& entry = lex_.landmarks()[route_.landmarks[symbol - 1].entry];
    const std::string id = "LM" + std::to_string(symbol);
    map_.nodes.push_back({id, NodeKind::kLandmark,
                          id + "\n" + entry.name + "\n(" + toString(entry.feature_class) + ")", 0,
                          symbol});
    landmark_nodes_[symbol] = map_.nodes.size() - 1;
    return landmark_nodes_[symbol];
  }

  const SymbolicRoute& route_;
  const Lexicon& lex_;
  TopologicalMap map_;
  std::vector<size_t> landmark_nodes_;  // by symbol number
  std::vector<uint32_t> pending_;       // GO / CH_ORIENT actions since the last place
  size_t current_ = 0;
  uint32_t places_ = 0;
};

}  // namespace

TopologicalMap buildTopologicalMap(const SymbolicRoute& route, const Lexicon& lexicon) {
  return MapBuilder(route, lexicon).build();
}

const char* toString(NodeKind kind) {
  switch (kind) {
    case NodeKind::kStart: return "start";
    case NodeKind::kPlace: return "place";
    case NodeKind::kDecision: return "decision";
    case NodeKind::kGoal: return "goal";
    case NodeKind::kLandmark: return "landmark";
  }
  return "?";
}

}  // namespace ril_interpreter
