// Shared fixtures of the interpreter tests: the shipped lexicon and small helpers.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "ril_interpreter/format.h"
#include "ril_interpreter/interpreter.h"

namespace ril_interpreter {

inline const Interpreter& shippedInterpreter() {
  static const Interpreter interpreter(Lexicon::fromFile(RIL_DEFAULT_LEXICON));
  return interpreter;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline SymbolicRoute interpret(const std::string& text, Language language = Language::kAuto) {
  return shippedInterpreter().interpret(text, language);
}

inline std::string script(const std::string& text, Language language = Language::kAuto) {
  return formatFig4(interpret(text, language), shippedInterpreter().lexicon());
}

inline std::string canonicalRil(const std::string& text, Language language = Language::kAuto) {
  return formatRil(interpret(text, language), shippedInterpreter().lexicon());
}

inline int countSeverity(const SymbolicRoute& route, Severity severity) {
  int n = 0;
  for (const Diagnostic& d : route.diagnostics) n += d.severity == severity;
  return n;
}

}  // namespace ril_interpreter
