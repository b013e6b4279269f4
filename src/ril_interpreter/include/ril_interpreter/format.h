// Text forms of the interpreter's results: the Fig. 4 script, canonical RIL, JSON, DOT.
#pragma once

#include <string>

#include "ril_interpreter/lexicon.h"
#include "ril_interpreter/route.h"
#include "ril_interpreter/topological_map.h"

namespace ril_interpreter {

// One script line exactly as the paper's Fig. 4 prints it (no newline).
std::string formatFig4Line(const SymbolicRoute& route, const SymbolicAction& action,
                           const Lexicon& lexicon);
// The whole script, one line per action, each ended by '\n'.
std::string formatFig4(const SymbolicRoute& route, const Lexicon& lexicon);

// The analysed instructions as canonical RIL (defaults filled in, ignored words dropped).
std::string formatRil(const SymbolicRoute& route, const Lexicon& lexicon);

std::string routeToJson(const SymbolicRoute& route, const Lexicon& lexicon);
std::string mapToJson(const TopologicalMap& map);
std::string mapToDot(const TopologicalMap& map);

// "source:line:column: severity: message (expected: ...)"
std::string formatDiagnostic(const Diagnostic& d, const std::string& source);

// "RIGHT(LM3,rsys5)" inside a relation; exposed for the ROS conversion.
std::string formatRelation(const SymbolicAction& action, const RelationTerm& term);

}  // namespace ril_interpreter
