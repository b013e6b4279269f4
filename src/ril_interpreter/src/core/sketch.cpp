// Sketch front end: JSON -> typed sketch (checked once) -> map reasoning -> RIL -> Interpreter.
// This file is the glue of the steps and the helpers they share; the steps themselves:
// sketch_parser.cpp (JSON -> Sketch), sketch_reasoner.cpp (Sketch -> RIL), sketch_writer.cpp
// (Sketch -> canonical JSON), sketch_svg.cpp (SVG -> JSON).
#include "ril_interpreter/sketch.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "sketch_internal.h"

namespace ril_interpreter {

namespace sketch_detail {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string elementName(const char* list, size_t index, const std::string& id) {
  std::string s = std::string(list) + "[" + std::to_string(index) + "]";
  if (!id.empty()) s += " \"" + (id.size() > 40 ? id.substr(0, 37) + "..." : id) + "\"";
  return s;
}

void addDiagnostic(std::vector<SketchDiagnostic>& out, Severity severity, const std::string& element,
                   const std::string& message, const std::string& expected) {
  SketchDiagnostic d;
  d.severity = severity;
  d.element = element;
  d.message = message;
  d.expected = expected;
  out.push_back(std::move(d));
}

}  // namespace sketch_detail

std::optional<Sketch> parseSketchText(std::string_view text, const Lexicon& lexicon,
                                      std::vector<SketchDiagnostic>& out) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '<') return parseSketchSvg(text, lexicon, out);
  return parseSketch(text, lexicon, out);
}

SketchConversion convertSketch(std::string_view json_text, const Interpreter& interpreter) {
  SketchConversion c;
  std::vector<SketchDiagnostic> parse_diagnostics;
  c.sketch = parseSketchText(json_text, interpreter.lexicon(), parse_diagnostics);
  if (c.sketch) c.reading = readSketch(*c.sketch, interpreter.lexicon());
  c.reading.diagnostics.insert(c.reading.diagnostics.begin(), parse_diagnostics.begin(),
                               parse_diagnostics.end());
  c.reading.readable = c.sketch && std::none_of(c.reading.diagnostics.begin(), c.reading.diagnostics.end(),
                                                [](const SketchDiagnostic& d) { return d.severity == Severity::kError; });
  c.route = interpreter.interpret(c.reading.ril, Language::kRil);
  return c;
}

std::string formatSketchDiagnostic(const SketchDiagnostic& d, const std::string& source) {
  std::string s = source;
  if (d.pos.line > 0) s += ":" + std::to_string(d.pos.line) + ":" + std::to_string(d.pos.column);
  if (!d.element.empty()) s += ": " + d.element;
  s += std::string(": ") + toString(d.severity) + ": " + d.message;
  if (!d.expected.empty()) s += " (expected: " + d.expected + ")";
  return s;
}

}  // namespace ril_interpreter
