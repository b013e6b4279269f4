#include "ril_interpreter/format.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace ril_interpreter {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order written

// Compact, one line; bytes of a route that are not UTF-8 become U+FFFD, never an exception.
std::string dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n"; }

std::string landmarkList(const SymbolicRoute& route, const SymbolicAction& a,
                         const Lexicon& lexicon) {
  std::string out;
  std::vector<uint32_t> listed;
  for (int r = 0; r < a.relation_count; ++r) {
    for (int l = 0; l < a.relations[r].landmark_count; ++l) {
      const uint32_t n = a.relations[r].landmarks[l];
      if (std::find(listed.begin(), listed.end(), n) != listed.end()) continue;
      listed.push_back(n);
      const LandmarkEntry& e = lexicon.landmarks()[route.landmarks[n - 1].entry];
      if (!out.empty()) out += ',';
      out += "LM" + std::to_string(n) + "( " + e.name + "," + toString(e.feature_class) + ")";
    }
  }
  return out.empty() ? "-----" : out;
}

Json landmarkJson(const SymbolicRoute& route, uint32_t n, const Lexicon& lexicon) {
  const LandmarkEntry& e = lexicon.landmarks()[route.landmarks[n - 1].entry];
  Json j;
  j["id"] = "LM" + std::to_string(n);
  j["name"] = e.name;
  j["feature_class"] = toString(e.feature_class);
  j["definite"] = e.definite;
  j["appearance_model"] = e.appearance_model;
  return j;
}

std::string dotEscape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

const char* fillColorOf(const std::string& label) {
  if (label.find("(Shape)") != std::string::npos) return "#f4d6a0";
  if (label.find("(Symbol)") != std::string::npos) return "#f7b2b2";
  if (label.find("(Color)") != std::string::npos) return "#b8e0b0";
  return "#d0d0e8";  // Texture
}

}  // namespace

std::string formatRelation(const SymbolicAction& a, const RelationTerm& t) {
  std::string out = std::string(t.region) + "(";
  if (t.count > 0) out += "NTH(" + std::to_string(t.count) + "),";
  for (int l = 0; l < t.landmark_count; ++l) out += "LM" + std::to_string(t.landmarks[l]) + ",";
  out += "rsys" + std::to_string(a.rsys) + ")";
  return out;
}

std::string formatFig4Line(const SymbolicRoute& route, const SymbolicAction& a,
                           const Lexicon& lexicon) {
  const std::string var = a.variableName();
  std::string out = std::to_string(a.segment) + "-!" + toString(a.action) + "(x," + var + ");;";
  for (int r = 0; r < a.relation_count; ++r) {
    if (r > 0) out += ',';
    out += std::string(a.relations[r].relation) + "(" + var + "," +
           formatRelation(a, a.relations[r]) + ")";
  }
  out += ";;" + landmarkList(route, a, lexicon);
  return out;
}

std::string formatFig4(const SymbolicRoute& route, const Lexicon& lexicon) {
  std::string out;
  for (const SymbolicAction& a : route.actions) out += formatFig4Line(route, a, lexicon) + "\n";
  return out;
}

std::string formatRil(const SymbolicRoute& route, const Lexicon& lexicon) {
  std::string out;
  for (const AnalysedInstruction& instr : route.instructions) {
    if (instr.status == InstructionStatus::kSkipped) {
      out += "# skipped: " + std::string(instr.span.in(route.text).substr(0, 80)) + "\n";
      continue;
    }
    out += std::string("$") + toString(*instr.command) + "(";
    for (size_t i = 0; i < instr.fills.size(); ++i) {
      const Fill& f = instr.fills[i];
      if (i > 0) out += ", ";
      switch (f.kind) {
        case kSlotCount: out += std::to_string(f.value); break;
        case kSlotPre: out += lexicon.prepositions()[f.value].name; break;
        case kSlotDirection: out += lexicon.directions()[f.value]; break;
        case kSlotLandmark: out += lexicon.landmarks()[f.value].name; break;
      }
    }
    out += ")\n";
  }
  return out;
}

namespace {

Json relationJson(const SymbolicAction& a, const RelationTerm& t) {
  Json j;
  j["relation"] = t.relation;
  j["relation_class"] = toString(t.relation_class);
  j["region"] = t.region;
  j["subject"] = a.variableName();
  j["landmark_ids"] = Json::array();
  for (int l = 0; l < t.landmark_count; ++l) j["landmark_ids"].push_back("LM" + std::to_string(t.landmarks[l]));
  j["count"] = uint64_t{t.count};
  j["reference_system"] = "rsys" + std::to_string(a.rsys);
  return j;
}

Json actionJson(const SymbolicRoute& route, const SymbolicAction& a, const Lexicon& lexicon) {
  Json j;
  j["segment"] = uint64_t{a.segment};
  j["action"] = toString(a.action);
  j["variables"] = Json::array({"x", a.variableName()});
  j["relations"] = Json::array();
  j["landmarks"] = Json::array();
  for (int r = 0; r < a.relation_count; ++r) {
    j["relations"].push_back(relationJson(a, a.relations[r]));
    for (int l = 0; l < a.relations[r].landmark_count; ++l)
      j["landmarks"].push_back(landmarkJson(route, a.relations[r].landmarks[l], lexicon));
  }
  j["direction"] = a.direction >= 0 ? lexicon.directions()[a.direction] : "";
  j["count"] = uint64_t{a.count};
  j["reference_system"] = "rsys" + std::to_string(a.rsys);
  j["command"] = toString(a.command);
  j["source_instruction"] = route.sourceOf(a);
  j["line"] = uint64_t{route.instructions[a.instruction].pos.line};
  j["column"] = uint64_t{route.instructions[a.instruction].pos.column};
  j["script"] = formatFig4Line(route, a, lexicon);
  return j;
}

}  // namespace

std::string routeToJson(const SymbolicRoute& route, const Lexicon& lexicon) {
  Json j;
  j["language"] = toString(route.language);
  j["executable"] = route.executable;
  j["segment_count"] = uint64_t{route.segment_count};
  j["actions"] = Json::array();
  for (const SymbolicAction& a : route.actions) j["actions"].push_back(actionJson(route, a, lexicon));
  j["diagnostics"] = Json::array();
  for (const Diagnostic& d : route.diagnostics) {
    Json e;
    e["severity"] = toString(d.severity);
    e["line"] = uint64_t{d.pos.line};
    e["column"] = uint64_t{d.pos.column};
    e["message"] = d.message;
    e["expected"] = d.expected;
    e["repaired"] = d.repaired;
    j["diagnostics"].push_back(std::move(e));
  }
  j["script"] = formatFig4(route, lexicon);
  return dump(j);
}

std::string mapToJson(const TopologicalMap& map) {
  Json j;
  j["nodes"] = Json::array();
  for (const TopoNode& n : map.nodes) {
    Json e;
    e["id"] = n.id;
    e["kind"] = toString(n.kind);
    e["label"] = n.label;
    e["segment"] = uint64_t{n.segment};
    j["nodes"].push_back(std::move(e));
  }
  j["edges"] = Json::array();
  for (const TopoEdge& edge : map.edges) {
    Json e;
    e["source"] = map.nodes[edge.source].id;
    e["target"] = map.nodes[edge.target].id;
    e["kind"] = edge.kind == EdgeKind::kRoute ? "route" : "relation";
    e["direction"] = edge.direction;
    e["relation"] = edge.relation;
    e["segment"] = uint64_t{edge.segment};
    e["actions"] = edge.actions;
    j["edges"].push_back(std::move(e));
  }
  return dump(j);
}

std::string mapToDot(const TopologicalMap& map) {
  std::string out =
      "digraph route {\n"
      "  rankdir=TB;\n"
      "  node [fontname=\"Helvetica\", fontsize=11];\n"
      "  forcelabels=true;\n"
      "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (const TopoNode& n : map.nodes) {
    out += "  \"" + n.id + "\" [label=\"" + dotEscape(n.label) + "\"";
    switch (n.kind) {
      case NodeKind::kStart: out += ", shape=house, style=filled, fillcolor=\"#9fd3ff\""; break;
      case NodeKind::kGoal: out += ", shape=doubleoctagon, style=filled, fillcolor=\"#ffd27f\""; break;
      case NodeKind::kDecision: out += ", shape=diamond"; break;
      case NodeKind::kPlace: out += ", shape=ellipse"; break;
      case NodeKind::kLandmark:
        out += std::string(", shape=box, style=\"rounded,filled\", fillcolor=\"") +
               fillColorOf(n.label) + "\"";
        break;
    }
    out += "];\n";
  }
  for (const TopoEdge& e : map.edges) {
    const std::string& from = map.nodes[e.source].id;
    const std::string& to = map.nodes[e.target].id;
    if (e.kind == EdgeKind::kRoute) {
      out += "  \"" + from + "\" -> \"" + to + "\" [label=\"" + dotEscape(e.direction) +
             "\", penwidth=2];\n";
    } else {
      // An xlabel, placed after the layout: a label on an edge within one rank (rank=same) sends
      // dot through its flat-edge labelling, which frees a block twice (graphviz 2.42:
      // valgrind, invalid free under gvFreeLayout, after flat_edges' realloc).
      out += "  \"" + from + "\" -> \"" + to + "\" [xlabel=\"" + dotEscape(e.relation + " " + e.direction) +
             "\", style=dashed, arrowhead=none];\n";
      out += "  { rank=same; \"" + from + "\"; \"" + to + "\"; }\n";
    }
  }
  out += "}\n";
  return out;
}

std::string formatDiagnostic(const Diagnostic& d, const std::string& source) {
  std::string out = source + ":" + std::to_string(d.pos.line) + ":" + std::to_string(d.pos.column) +
                    ": " + toString(d.severity) + ": " + d.message;
  if (!d.expected.empty()) out += " (expected: " + d.expected + ")";
  return out;
}

}  // namespace ril_interpreter
