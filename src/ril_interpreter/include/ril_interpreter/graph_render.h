// Headless rendering of DOT graphs with the Graphviz library (no display needed).
#pragma once

#include <string>

namespace ril_interpreter {

// Lays out `dot` with Graphviz's dot engine and writes it to `path` in `format` (png, svg,
// pdf, ...). Returns false and sets *error when the graph or the output cannot be made.
bool renderDot(const std::string& dot, const std::string& format, const std::string& path,
               std::string* error);

}  // namespace ril_interpreter
