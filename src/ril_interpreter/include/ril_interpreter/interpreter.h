// The instruction interpreter of the paper's Fig. 3: parser, lexicon, syntactic analysis,
// segmentation and symbolic generator. ROS-free; never throws on route input.
#pragma once

#include <cstddef>
#include <string_view>

#include "ril_interpreter/lexicon.h"
#include "ril_interpreter/route.h"

namespace ril_interpreter {

struct InterpreterOptions {
  size_t max_text_bytes = 64 * 1024;  // longer routes are refused with a diagnostic
};

class Interpreter {
 public:
  explicit Interpreter(Lexicon lexicon, InterpreterOptions options = {});

  // Reads a route in RIL or controlled English (kAuto: detectLanguage). The result refers
  // to this interpreter's lexicon and must not outlive it.
  SymbolicRoute interpret(std::string_view text, Language language = Language::kAuto) const;

  const Lexicon& lexicon() const { return lexicon_; }
  const InterpreterOptions& options() const { return options_; }

 private:
  Lexicon lexicon_;
  InterpreterOptions options_;
};

// Steps of interpret(), exposed for tests and tools.
AnalysedInstruction analyseInstruction(const RawInstruction& raw, std::string_view text,
                                       const Lexicon& lexicon, std::vector<Diagnostic>& out);
// Applies the paper's route-level rules and generates the segmented script.
void generateScript(SymbolicRoute& route, const Lexicon& lexicon);

}  // namespace ril_interpreter
