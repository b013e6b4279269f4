// ril_sketch: the paper's graphical route description from the command line, without ROS.
//   ril_sketch convert [--format both|ril|fig4|json] [--lexicon FILE] [--map-png F] [--map-svg F] SKETCH|-
//   ril_sketch render [--lexicon FILE] [--width PX] SKETCH|- -o OUT.png|OUT.svg
// SKETCH is JSON, or SVG of the same meaning (docs/ril.md, "Sketches").
// Diagnostics go to stderr. Exit code: 0 the sketch reads into an executable route, 1 it does
// not (diagnostics say why), 2 usage, input, lexicon or output error.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "read_input.h"
#include "ril_interpreter/format.h"
#include "ril_interpreter/graph_render.h"
#include "ril_interpreter/interpreter.h"
#include "ril_interpreter/sketch.h"
#include "ril_interpreter/sketch_render.h"
#include "ril_interpreter/topological_map.h"

namespace {

using namespace ril_interpreter;

constexpr const char* kUsage =
    "usage: ril_sketch convert [--format both|ril|fig4|json] [--lexicon FILE]\n"
    "                          [--map-png FILE] [--map-svg FILE] SKETCH.json|SKETCH.svg|-\n"
    "       ril_sketch render [--lexicon FILE] [--width PX] SKETCH.json|SKETCH.svg|- -o OUT.png|OUT.svg\n";

int usage(const std::string& problem) {
  std::cerr << "ril_sketch: " << problem << "\n" << kUsage;
  return 2;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string diagnosticsJson(const std::vector<SketchDiagnostic>& diagnostics) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const SketchDiagnostic& d : diagnostics) {
    nlohmann::ordered_json e;
    e["severity"] = toString(d.severity);
    e["element"] = d.element;
    e["message"] = d.message;
    e["expected"] = d.expected;
    if (d.pos.line) {
      e["line"] = d.pos.line;
      e["column"] = d.pos.column;
    }
    arr.push_back(e);
  }
  return arr.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("no command");
  const std::string command = argv[1];
  if (command == "-h" || command == "--help") {
    std::cout << kUsage;
    return 0;
  }
  if (command != "convert" && command != "render") return usage("unknown command '" + command + "'");
  std::string format = "both", input, output, map_png, map_svg;
  const char* env_lexicon = std::getenv("RIL_LEXICON");
  std::string lexicon_path = env_lexicon ? env_lexicon : RIL_DEFAULT_LEXICON;
  SketchRenderOptions render_options;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (arg == "--format") format = value();
    else if (arg == "--lexicon") lexicon_path = value();
    else if (arg == "--map-png") map_png = value();
    else if (arg == "--map-svg") map_svg = value();
    else if (arg == "-o" || arg == "--output") output = value();
    else if (arg == "--width") {
      const std::string v = value();
      char* end = nullptr;
      const long w = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end || w < 100 || w > 10000) return usage("--width needs a number from 100 to 10000");
      render_options.width = static_cast<int>(w);
    } else if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (arg.size() > 1 && arg[0] == '-') {
      return usage("unknown option " + arg);
    } else if (input.empty()) {
      input = arg;
    } else {
      return usage("more than one sketch given");
    }
  }
  if (input.empty()) return usage("no sketch given");
  if (format != "both" && format != "ril" && format != "fig4" && format != "json")
    return usage("unknown format '" + format + "'");
  if (command == "render") {
    if (output.empty()) return usage("render needs -o OUT.png or OUT.svg");
    if (!endsWith(output, ".png") && !endsWith(output, ".svg"))
      return usage("the output must end in .png or .svg");
  }

  const std::optional<std::string> text = readInput(input);
  if (!text) {
    std::cerr << "ril_sketch: cannot read " << input << "\n";
    return 2;
  }
  const std::string source = input == "-" ? "<stdin>" : input;
  std::optional<Interpreter> interpreter;
  try {
    interpreter.emplace(Lexicon::fromFile(lexicon_path));
  } catch (const LexiconError& e) {
    std::cerr << "ril_sketch: bad lexicon: " << e.what() << "\n";
    return 2;
  }
  const Lexicon& lexicon = interpreter->lexicon();

  if (command == "render") {
    std::vector<SketchDiagnostic> diagnostics;
    const std::optional<Sketch> sketch = parseSketchText(*text, lexicon, diagnostics);
    for (const SketchDiagnostic& d : diagnostics) std::cerr << formatSketchDiagnostic(d, source) << "\n";
    if (!sketch) return 2;
    std::string error;
    if (!renderSketch(*sketch, lexicon, output, render_options, &error)) {
      std::cerr << "ril_sketch: " << error << "\n";
      return 2;
    }
    return 0;
  }

  const SketchConversion c = convertSketch(*text, *interpreter);
  for (const SketchDiagnostic& d : c.reading.diagnostics) std::cerr << formatSketchDiagnostic(d, source) << "\n";
  if (!c.sketch) return 2;
  const std::string ril_source = source + " (as RIL)";
  for (const Diagnostic& d : c.route.diagnostics) std::cerr << formatDiagnostic(d, ril_source) << "\n";
  const std::string script = formatFig4(c.route, lexicon);
  if (format == "both") std::cout << c.reading.ril << "\n" << script;
  else if (format == "ril") std::cout << c.reading.ril;
  else if (format == "fig4") std::cout << script;
  else {
    nlohmann::ordered_json doc;
    doc["readable"] = c.reading.readable;
    doc["executable"] = c.route.executable;
    doc["snap"] = c.reading.snap;
    doc["ril"] = c.reading.ril;
    doc["sources"] = c.reading.sources;
    doc["script"] = script;
    doc["sketch_diagnostics"] = nlohmann::ordered_json::parse(diagnosticsJson(c.reading.diagnostics));
    doc["route"] = nlohmann::ordered_json::parse(routeToJson(c.route, lexicon));
    std::cout << doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  }
  const TopologicalMap map = buildTopologicalMap(c.route, lexicon);
  std::string error;
  for (const auto& [path, kind] : {std::pair{map_png, "png"}, std::pair{map_svg, "svg"}}) {
    if (!path.empty() && !renderDot(mapToDot(map), kind, path, &error)) {
      std::cerr << "ril_sketch: " << error << "\n";
      return 2;
    }
  }
  if (!c.ok()) {
    std::cerr << source << ": " << (c.reading.readable ? "route refused (not executable)" : "the sketch cannot be read as it is drawn") << "\n";
    return 1;
  }
  return 0;
}
