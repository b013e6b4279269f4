// libFuzzer target of the sketch front end: any bytes as a sketch (JSON or SVG) must give an
// answer (diagnostics, RIL, a route), never a crash, a hang or a leak.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ril_interpreter/sketch.h"

using namespace ril_interpreter;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Interpreter interpreter(Lexicon::fromFile(RIL_FUZZ_LEXICON));
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const SketchConversion c = convertSketch(text, interpreter);
  if (c.reading.sources.size() != static_cast<size_t>(std::count(c.reading.ril.begin(), c.reading.ril.end(), '\n')))
    __builtin_trap();
  return 0;
}
