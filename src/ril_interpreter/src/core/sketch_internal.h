// Private to the sketch front end (sketch.cpp, sketch_parser.cpp, sketch_reasoner.cpp,
// sketch_writer.cpp): the helpers the parser and the reasoner both use, so that their
// diagnostics read alike. Not installed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ril_interpreter/sketch.h"

namespace ril_interpreter::sketch_detail {

// A number as diagnostics print it: at most four significant digits.
std::string num(double v);

// "moves[2]", or "moves[2] \"id\"" with the id cut to 40 characters.
std::string elementName(const char* list, size_t index, const std::string& id);

void addDiagnostic(std::vector<SketchDiagnostic>& out, Severity severity, const std::string& element,
                   const std::string& message, const std::string& expected);

// "a, b, c": the lists that diagnostics and sources name.
template <typename Strings>
std::string joinComma(const Strings& items) {
  std::string s;
  for (const std::string& e : items) s += (s.empty() ? "" : ", ") + e;
  return s;
}

}  // namespace ril_interpreter::sketch_detail
