#include "ril_interpreter/msg_conversion.h"

#include <unordered_map>

#include "ril_interpreter/format.h"

namespace ril_interpreter {
namespace {

ril_msgs::LandmarkRef landmarkMsg(const SymbolicRoute& route, uint32_t symbol,
                                  const Lexicon& lexicon) {
  const LandmarkEntry& e = lexicon.landmarks()[route.landmarks[symbol - 1].entry];
  ril_msgs::LandmarkRef msg;
  msg.id = "LM" + std::to_string(symbol);
  msg.name = e.name;
  msg.feature_class = toString(e.feature_class);
  msg.definite = e.definite;
  msg.appearance_model = e.appearance_model;
  return msg;
}

ril_msgs::SymbolicAction actionMsg(const SymbolicRoute& route, const SymbolicAction& a,
                                   const Lexicon& lexicon) {
  ril_msgs::SymbolicAction msg;
  msg.segment = a.segment;
  msg.action = toString(a.action);
  msg.variables = {"x", a.variableName()};
  for (int r = 0; r < a.relation_count; ++r) {
    const RelationTerm& t = a.relations[r];
    ril_msgs::SpatialRelation rel;
    rel.relation = std::string(t.relation);
    rel.relation_class = toString(t.relation_class);
    rel.region = std::string(t.region);
    rel.subject = a.variableName();
    rel.count = t.count;
    rel.reference_system = "rsys" + std::to_string(a.rsys);
    for (int l = 0; l < t.landmark_count; ++l) {
      rel.landmark_ids.push_back("LM" + std::to_string(t.landmarks[l]));
      msg.landmarks.push_back(landmarkMsg(route, t.landmarks[l], lexicon));
    }
    msg.relations.push_back(rel);
  }
  msg.direction = a.direction >= 0 ? lexicon.directions()[a.direction] : "";
  msg.count = a.count;
  msg.reference_system = "rsys" + std::to_string(a.rsys);
  msg.command = toString(a.command);
  msg.source_instruction = std::string(route.sourceOf(a));
  msg.line = route.instructions[a.instruction].pos.line;
  msg.column = route.instructions[a.instruction].pos.column;
  msg.script = formatFig4Line(route, a, lexicon);
  return msg;
}

}  // namespace

ril_msgs::SymbolicRoute toMsg(const SymbolicRoute& route, const Lexicon& lexicon) {
  ril_msgs::SymbolicRoute msg;
  msg.text = route.text;
  msg.language = toString(route.language);
  for (const SymbolicAction& a : route.actions) msg.actions.push_back(actionMsg(route, a, lexicon));
  for (const Diagnostic& d : route.diagnostics) {
    ril_msgs::Diagnostic dm;
    dm.severity = static_cast<uint8_t>(d.severity);
    dm.line = d.pos.line;
    dm.column = d.pos.column;
    dm.message = d.message;
    dm.expected = d.expected;
    dm.repaired = d.repaired;
    msg.diagnostics.push_back(dm);
  }
  msg.executable = route.executable;
  msg.segment_count = route.segment_count;
  msg.script = formatFig4(route, lexicon);
  return msg;
}

ril_msgs::TopologicalMap toMsg(const TopologicalMap& map, const SymbolicRoute& route,
                               const Lexicon& lexicon) {
  ril_msgs::TopologicalMap msg;
  for (const TopoNode& n : map.nodes) {
    ril_msgs::TopologicalNode nm;
    nm.id = n.id;
    nm.kind = static_cast<uint8_t>(n.kind);
    nm.label = n.label;
    nm.segment = n.segment;
    if (n.landmark > 0) nm.landmark = landmarkMsg(route, n.landmark, lexicon);
    msg.nodes.push_back(nm);
  }
  for (const TopoEdge& e : map.edges) {
    ril_msgs::TopologicalEdge em;
    em.source = map.nodes[e.source].id;
    em.target = map.nodes[e.target].id;
    em.kind = static_cast<uint8_t>(e.kind);
    em.direction = e.direction;
    em.relation = e.relation;
    em.segment = e.segment;
    for (uint32_t k : e.actions) em.actions.push_back(actionMsg(route, route.actions[k], lexicon));
    msg.edges.push_back(em);
  }
  return msg;
}

void interpretToMsgs(const Interpreter& interpreter, const std::string& text, Language language,
                     const ros::Time& stamp, ril_msgs::SymbolicRoute* route,
                     ril_msgs::TopologicalMap* map) {
  const SymbolicRoute result = interpreter.interpret(text, language);
  *route = toMsg(result, interpreter.lexicon());
  *map = toMsg(buildTopologicalMap(result, interpreter.lexicon()), result, interpreter.lexicon());
  route->header.stamp = map->header.stamp = stamp;
}

void convertSketchToMsgs(const Interpreter& interpreter, const std::string& sketch_json,
                         const ros::Time& stamp, ril_msgs::ConvertSketch::Response* response) {
  const SketchConversion c = convertSketch(sketch_json, interpreter);
  response->readable = c.reading.readable;
  response->ril = c.reading.ril;
  response->ril_sources = c.reading.sources;
  response->sketch_diagnostics.clear();
  for (const SketchDiagnostic& d : c.reading.diagnostics) {
    ril_msgs::SketchDiagnostic dm;
    dm.severity = static_cast<uint8_t>(d.severity);
    dm.element = d.element;
    dm.message = d.message;
    dm.expected = d.expected;
    dm.line = d.pos.line;
    dm.column = d.pos.column;
    response->sketch_diagnostics.push_back(dm);
  }
  response->route = toMsg(c.route, interpreter.lexicon());
  response->map = toMsg(buildTopologicalMap(c.route, interpreter.lexicon()), c.route, interpreter.lexicon());
  response->route.header.stamp = response->map.header.stamp = stamp;
}

TopologicalMap fromMsg(const ril_msgs::TopologicalMap& msg) {
  TopologicalMap map;
  std::unordered_map<std::string, size_t> index;
  for (const ril_msgs::TopologicalNode& nm : msg.nodes) {
    index[nm.id] = map.nodes.size();
    TopoNode n;
    n.id = nm.id;
    n.kind = nm.kind <= static_cast<uint8_t>(NodeKind::kLandmark) ? static_cast<NodeKind>(nm.kind)
                                                                   : NodeKind::kPlace;
    n.label = nm.label;
    n.segment = nm.segment;
    map.nodes.push_back(n);
  }
  for (const ril_msgs::TopologicalEdge& em : msg.edges) {
    const auto source = index.find(em.source), target = index.find(em.target);
    if (source == index.end() || target == index.end()) continue;  // dangling: not drawable
    TopoEdge e;
    e.source = source->second;
    e.target = target->second;
    e.kind = em.kind == ril_msgs::TopologicalEdge::RELATION ? EdgeKind::kRelation : EdgeKind::kRoute;
    e.direction = em.direction;
    e.relation = em.relation;
    e.segment = em.segment;
    map.edges.push_back(e);
  }
  return map;
}

}  // namespace ril_interpreter
