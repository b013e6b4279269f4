// The two verbal front ends: RIL statements and controlled English sentences, both read into
// RawInstructions for the one syntactic analysis.
#pragma once

#include <string_view>
#include <vector>

#include "ril_interpreter/lexicon.h"
#include "ril_interpreter/route.h"

namespace ril_interpreter {

// RIL: instructions end at a newline or ';', '#' starts a comment, each instruction is
// $COMMAND(argument, ...). Malformed punctuation is repaired with a note.
std::vector<RawInstruction> readRil(std::string_view text, const Lexicon& lexicon);

// Controlled English (docs/ril.md): imperative and descriptive route sentences.
std::vector<RawInstruction> readEnglish(std::string_view text, const Lexicon& lexicon);

// Auto-detection: RIL when the first instruction starts with '$' (or is COMMAND(...)).
Language detectLanguage(std::string_view text);

}  // namespace ril_interpreter
