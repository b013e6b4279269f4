// ril_parse: route file (or stdin) -> symbolic script, without ROS.
//   ril_parse [--format fig4|json|dot|map-json|ril] [--language auto|ril|en]
//             [--lexicon FILE] [--max-bytes N] [--map-png FILE] [--map-svg FILE] [FILE|-]
// Diagnostics go to stderr. Exit code: 0 executable, 1 refused, 2 usage or set-up error.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "read_input.h"
#include "ril_interpreter/format.h"
#include "ril_interpreter/graph_render.h"
#include "ril_interpreter/interpreter.h"
#include "ril_interpreter/topological_map.h"

namespace {

constexpr const char* kUsage =
    "usage: ril_parse [--format fig4|json|dot|map-json|ril] [--language auto|ril|en]\n"
    "                 [--lexicon FILE] [--max-bytes N] [--map-png FILE] [--map-svg FILE]\n"
    "                 [FILE|-]\n";

int usage(const std::string& problem) {
  std::cerr << "ril_parse: " << problem << "\n" << kUsage;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ril_interpreter;
  std::string format = "fig4", input = "-", map_png, map_svg;
  const char* env_lexicon = std::getenv("RIL_LEXICON");
  std::string lexicon_path = env_lexicon ? env_lexicon : RIL_DEFAULT_LEXICON;
  Language language = Language::kAuto;
  InterpreterOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (arg == "--format") format = value();
    else if (arg == "--lexicon") lexicon_path = value();
    else if (arg == "--map-png") map_png = value();
    else if (arg == "--map-svg") map_svg = value();
    else if (arg == "--language") {
      const auto parsed = languageFromString(value());
      if (!parsed) return usage("--language must be auto, ril or en");
      language = *parsed;
    } else if (arg == "--max-bytes") {
      const std::string v = value();
      char* end = nullptr;
      options.max_text_bytes = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || *end) return usage("--max-bytes needs a number");
    } else if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (arg.size() > 1 && arg[0] == '-' && arg != "-") {
      return usage("unknown option " + arg);
    } else {
      input = arg;
    }
  }
  if (format != "fig4" && format != "json" && format != "dot" && format != "map-json" &&
      format != "ril")
    return usage("unknown format '" + format + "'");

  const std::optional<std::string> text = readInput(input);
  if (!text) {
    std::cerr << "ril_parse: cannot read " << input << "\n";
    return 2;
  }
  std::optional<Interpreter> interpreter;
  try {
    interpreter.emplace(Lexicon::fromFile(lexicon_path), options);
  } catch (const LexiconError& e) {
    std::cerr << "ril_parse: bad lexicon: " << e.what() << "\n";
    return 2;
  }
  const Lexicon& lexicon = interpreter->lexicon();
  const SymbolicRoute route = interpreter->interpret(*text, language);
  const TopologicalMap map = buildTopologicalMap(route, lexicon);
  const std::string source = input == "-" ? "<stdin>" : input;
  for (const Diagnostic& d : route.diagnostics) std::cerr << formatDiagnostic(d, source) << "\n";

  if (format == "fig4") std::cout << formatFig4(route, lexicon);
  else if (format == "json") std::cout << routeToJson(route, lexicon);
  else if (format == "dot") std::cout << mapToDot(map);
  else if (format == "map-json") std::cout << mapToJson(map);
  else std::cout << formatRil(route, lexicon);

  std::string error;
  for (const auto& [path, kind] : {std::pair{map_png, "png"}, std::pair{map_svg, "svg"}}) {
    if (!path.empty() && !renderDot(mapToDot(map), kind, path, &error)) {
      std::cerr << "ril_parse: " << error << "\n";
      return 2;
    }
  }
  if (!route.executable) {
    std::cerr << source << ": route refused (not executable)\n";
    return 1;
  }
  return 0;
}
