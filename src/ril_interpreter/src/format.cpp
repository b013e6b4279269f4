#include "ril_interpreter/format.h"

#include <algorithm>
#include <cstdio>

namespace ril_interpreter {
namespace {

// Minimal JSON writer: enough for the flat records of routes and maps.
class Json {
 public:
  Json& raw(const std::string& s) {
    out_ += s;
    return *this;
  }
  Json& str(std::string_view s) {
    out_ += '"';
    for (const char ch : s) {
      const unsigned char c = static_cast<unsigned char>(ch);
      switch (c) {
        case '"': out_ += "\\\""; break;
        case '\\': out_ += "\\\\"; break;
        case '\n': out_ += "\\n"; break;
        case '\r': out_ += "\\r"; break;
        case '\t': out_ += "\\t"; break;
        default:
          if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out_ += buf;
          } else {
            out_ += ch;
          }
      }
    }
    out_ += '"';
    return *this;
  }
  Json& key(const char* k) {
    comma();
    str(k).raw(":");
    fresh_ = true;
    return *this;
  }
  Json& value(std::string_view s) { return item().str(s); }
  Json& value(const char* s) { return value(std::string_view(s)); }  // not the bool overload
  Json& value(uint64_t n) { return item().raw(std::to_string(n)); }
  Json& value(bool b) { return item().raw(b ? "true" : "false"); }
  Json& open(char c) {
    item().out_ += c;
    fresh_ = true;
    return *this;
  }
  Json& close(char c) {
    out_ += c;
    fresh_ = false;
    return *this;
  }
  std::string take() { return std::move(out_) + "\n"; }

 private:
  Json& item() {
    comma();
    fresh_ = false;
    return *this;
  }
  void comma() {
    if (!fresh_) out_ += ',';
    fresh_ = false;
  }
  std::string out_;
  bool fresh_ = true;
};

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

void writeLandmark(Json& j, const SymbolicRoute& route, uint32_t n, const Lexicon& lexicon) {
  const LandmarkEntry& e = lexicon.landmarks()[route.landmarks[n - 1].entry];
  j.open('{')
      .key("id").value("LM" + std::to_string(n))
      .key("name").value(e.name)
      .key("feature_class").value(toString(e.feature_class))
      .key("definite").value(e.definite)
      .key("appearance_model").value(e.appearance_model)
      .close('}');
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

std::string routeToJson(const SymbolicRoute& route, const Lexicon& lexicon) {
  Json j;
  j.open('{')
      .key("language").value(toString(route.language))
      .key("executable").value(route.executable)
      .key("segment_count").value(uint64_t{route.segment_count})
      .key("actions").open('[');
  for (const SymbolicAction& a : route.actions) {
    const std::string var = a.variableName();
    j.open('{')
        .key("segment").value(uint64_t{a.segment})
        .key("action").value(toString(a.action))
        .key("variables").open('[').value("x").value(var).close(']')
        .key("relations").open('[');
    for (int r = 0; r < a.relation_count; ++r) {
      const RelationTerm& t = a.relations[r];
      j.open('{')
          .key("relation").value(t.relation)
          .key("relation_class").value(toString(t.relation_class))
          .key("region").value(t.region)
          .key("subject").value(var)
          .key("landmark_ids").open('[');
      for (int l = 0; l < t.landmark_count; ++l) j.value("LM" + std::to_string(t.landmarks[l]));
      j.close(']')
          .key("count").value(uint64_t{t.count})
          .key("reference_system").value("rsys" + std::to_string(a.rsys))
          .close('}');
    }
    j.close(']').key("landmarks").open('[');
    for (int r = 0; r < a.relation_count; ++r)
      for (int l = 0; l < a.relations[r].landmark_count; ++l)
        writeLandmark(j, route, a.relations[r].landmarks[l], lexicon);
    j.close(']')
        .key("direction").value(a.direction >= 0 ? lexicon.directions()[a.direction] : "")
        .key("count").value(uint64_t{a.count})
        .key("reference_system").value("rsys" + std::to_string(a.rsys))
        .key("command").value(toString(a.command))
        .key("source_instruction").value(route.sourceOf(a))
        .key("line").value(uint64_t{route.instructions[a.instruction].pos.line})
        .key("column").value(uint64_t{route.instructions[a.instruction].pos.column})
        .key("script").value(formatFig4Line(route, a, lexicon))
        .close('}');
  }
  j.close(']').key("diagnostics").open('[');
  for (const Diagnostic& d : route.diagnostics) {
    j.open('{')
        .key("severity").value(toString(d.severity))
        .key("line").value(uint64_t{d.pos.line})
        .key("column").value(uint64_t{d.pos.column})
        .key("message").value(d.message)
        .key("expected").value(d.expected)
        .key("repaired").value(d.repaired)
        .close('}');
  }
  j.close(']').key("script").value(formatFig4(route, lexicon)).close('}');
  return j.take();
}

std::string mapToJson(const TopologicalMap& map) {
  Json j;
  j.open('{').key("nodes").open('[');
  for (const TopoNode& n : map.nodes) {
    j.open('{')
        .key("id").value(n.id)
        .key("kind").value(toString(n.kind))
        .key("label").value(n.label)
        .key("segment").value(uint64_t{n.segment})
        .close('}');
  }
  j.close(']').key("edges").open('[');
  for (const TopoEdge& e : map.edges) {
    j.open('{')
        .key("source").value(map.nodes[e.source].id)
        .key("target").value(map.nodes[e.target].id)
        .key("kind").value(e.kind == EdgeKind::kRoute ? "route" : "relation")
        .key("direction").value(e.direction)
        .key("relation").value(e.relation)
        .key("segment").value(uint64_t{e.segment})
        .key("actions").open('[');
    for (uint32_t k : e.actions) j.value(uint64_t{k});
    j.close(']').close('}');
  }
  j.close(']').close('}');
  return j.take();
}

std::string mapToDot(const TopologicalMap& map) {
  std::string out =
      "digraph route {\n"
      "  rankdir=TB;\n"
      "  node [fontname=\"Helvetica\", fontsize=11];\n"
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
      out += "  \"" + from + "\" -> \"" + to + "\" [label=\"" + dotEscape(e.relation + " " + e.direction) +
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
