// libFuzzer target for the ROS-free core: both front ends, the analysis, the script
// generator, the topological map and every formatter, with invariants checked on each result.
// Built and run by scripts/fuzz.sh (docs/fuzzing.md).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "ril_interpreter/format.h"
#include "ril_interpreter/interpreter.h"
#include "ril_interpreter/topological_map.h"

#ifndef RIL_FUZZ_LEXICON
#define RIL_FUZZ_LEXICON "src/ril_interpreter/config/lexicon.yaml"
#endif

// Aborts, so that libFuzzer saves the input, when an invariant of the results is violated.
#define FUZZ_CHECK(cond)                                                                   \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::fprintf(stderr, "%s:%d: invariant violated: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                        \
    }                                                                                      \
  } while (0)

namespace {

using namespace ril_interpreter;

std::unique_ptr<Interpreter> interpreter;

void check(std::string_view text, Language language) {
  const Lexicon& lexicon = interpreter->lexicon();
  const SymbolicRoute route = interpreter->interpret(text, language);
  FUZZ_CHECK(route.language != Language::kAuto);
  FUZZ_CHECK(language == Language::kAuto || route.language == language);
  FUZZ_CHECK(!route.executable || !route.actions.empty());

  for (const SymbolicAction& a : route.actions) {
    FUZZ_CHECK(a.segment >= 1 && a.segment <= route.segment_count);
    FUZZ_CHECK(a.instruction < route.instructions.size());
    FUZZ_CHECK(a.relation_count <= kMaxRelations);
    for (int r = 0; r < a.relation_count; ++r) {
      const RelationTerm& t = a.relations[r];
      FUZZ_CHECK(t.landmark_count <= t.landmarks.size());
      for (int l = 0; l < t.landmark_count; ++l)
        FUZZ_CHECK(t.landmarks[l] >= 1 && t.landmarks[l] <= route.landmarks.size());
    }
  }
  for (size_t n = 0; n < route.landmarks.size(); ++n) {
    FUZZ_CHECK(route.landmarks[n].number == n + 1);
    FUZZ_CHECK(route.landmarks[n].entry >= 0 &&
               static_cast<size_t>(route.landmarks[n].entry) < lexicon.landmarks().size());
  }
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  for (const Diagnostic& d : route.diagnostics) FUZZ_CHECK(d.pos.line <= lines);

  const std::string script = formatFig4(route, lexicon);
  FUZZ_CHECK(static_cast<size_t>(std::count(script.begin(), script.end(), '\n')) ==
             route.actions.size());
  formatRil(route, lexicon);
  routeToJson(route, lexicon);
  for (const Diagnostic& d : route.diagnostics) formatDiagnostic(d, "fuzz");

  const TopologicalMap map = buildTopologicalMap(route, lexicon);
  FUZZ_CHECK(route.actions.empty() == map.nodes.empty());
  for (const TopoEdge& e : map.edges) {
    FUZZ_CHECK(e.source < map.nodes.size() && e.target < map.nodes.size());
    for (uint32_t k : e.actions) FUZZ_CHECK(k < route.actions.size());
  }
  mapToJson(map);
  mapToDot(map);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* env = std::getenv("RIL_LEXICON");
  const std::string path = env && *env ? env : RIL_FUZZ_LEXICON;
  try {
    interpreter = std::make_unique<Interpreter>(Lexicon::fromFile(path));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_interpreter: cannot load the lexicon %s: %s\n", path.c_str(),
                 e.what());
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (Language language : {Language::kAuto, Language::kRil, Language::kEnglish})
    check(text, language);
  return 0;
}
