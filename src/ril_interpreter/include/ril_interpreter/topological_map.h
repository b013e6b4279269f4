// The topological route map: places on the route and the landmarks seen from them, without
// any metric reference system (paper, "Topological map").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ril_interpreter/lexicon.h"
#include "ril_interpreter/route.h"

namespace ril_interpreter {

enum class NodeKind : uint8_t { kStart = 0, kPlace = 1, kDecision = 2, kGoal = 3, kLandmark = 4 };
enum class EdgeKind : uint8_t { kRoute = 0, kRelation = 1 };

struct TopoNode {
  std::string id;  // "P3" for places, "LM3" for landmarks
  NodeKind kind = NodeKind::kPlace;
  std::string label;
  uint32_t segment = 0;
  uint32_t landmark = 0;  // LMn for landmark nodes, 0 otherwise
};

struct TopoEdge {
  size_t source = 0;  // node indices
  size_t target = 0;
  EdgeKind kind = EdgeKind::kRoute;
  std::string direction;  // route: heading(s) along the edge; relation: the region
  std::string relation;   // relation edges: LOC, TO, ...
  uint32_t segment = 0;
  std::vector<uint32_t> actions;  // route edges: indices into SymbolicRoute::actions
};

struct TopologicalMap {
  std::vector<TopoNode> nodes;
  std::vector<TopoEdge> edges;
};

// Places: the start, every position action (BE_AT, VIEW) and the goal of every motion TO a
// landmark; a place where the orientation changes is a decision point. Route edges carry the
// GO / CH_ORIENT actions between consecutive places; relation edges tie places to landmarks.
TopologicalMap buildTopologicalMap(const SymbolicRoute& route, const Lexicon& lexicon);

const char* toString(NodeKind kind);

}  // namespace ril_interpreter
