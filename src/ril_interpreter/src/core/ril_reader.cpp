// The RIL parser: route text -> instructions -> words -> constituents.
#include <algorithm>
#include <cctype>

#include "ril_interpreter/front_ends.h"

namespace ril_interpreter {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

Diagnostic note(Severity severity, SourcePos pos, std::string message, std::string expected,
                bool repaired) {
  return {severity, pos, std::move(message), std::move(expected), repaired};
}

// Turns the words of one argument into constituents: the longest lexicon phrase at each
// word, determiners dropped, unknown words kept (the analysis ignores them with a warning).
void readArgument(const std::vector<Word>& words, size_t begin, size_t end,
                  const Lexicon& lexicon, std::vector<Constituent>& out) {
  size_t i = begin;
  while (i < end) {
    const Meaning* meaning = nullptr;
    const size_t length = lexicon.match(words, i, end, &meaning);
    if (length == 0) {
      out.push_back({Meaning{}, words[i].span, words[i].pos});
      ++i;
      continue;
    }
    if (!(meaning->determiner && meaning->slotKinds() == 0)) {
      const Word& last = words[i + length - 1];
      const TextSpan span{words[i].span.offset,
                          last.span.offset + last.span.length - words[i].span.offset};
      out.push_back({*meaning, span, words[i].pos});
    }
    i += length;
  }
}

// Reads one statement, e.g. "$PASS(KarStadt, RIGHT)", from its words.
RawInstruction readStatement(std::string_view text, TextSpan span, const std::vector<Word>& words,
                             const Lexicon& lexicon) {
  RawInstruction instr;
  instr.span = span;
  instr.pos = words.front().pos;
  instr.constituents.reserve(5);  // Table 1's longest syntax
  size_t i = 0;
  if (words[i].punct == '$') {
    ++i;
  } else if (!words[i].punct && lexicon.findCommand(words[i].norm)) {
    instr.notes.push_back(note(Severity::kWarning, words[i].pos,
                               "'$' missing before the command", "$" + words[i].norm, true));
  } else {
    instr.problem = "not a RIL instruction";
    return instr;
  }
  if (i >= words.size() || words[i].punct) {
    instr.problem = "not a RIL instruction";
    return instr;
  }
  const Word& command_word = words[i];
  instr.command = lexicon.findCommand(command_word.span.in(text));
  if (!instr.command) {
    instr.problem = "unknown command '" + std::string(command_word.span.in(text)) + "'";
    return instr;
  }
  ++i;
  const bool open = i < words.size() && words[i].punct == '(';
  if (open) {
    ++i;
  } else {
    instr.notes.push_back(note(Severity::kWarning, command_word.pos,
                               "'(' missing after the command", "(", true));
  }
  size_t arg_begin = i;
  bool closed = false;
  for (; i <= words.size(); ++i) {
    const char p = i < words.size() ? words[i].punct : ')';
    if (p == 0) continue;
    if (p == ',' || p == '|' || p == ')') {
      if (arg_begin == i && p != ')') {
        instr.notes.push_back(note(Severity::kWarning, words[i].pos, "empty argument",
                                   "an argument before ','", true));
      }
      readArgument(words, arg_begin, i, lexicon, instr.constituents);
      arg_begin = i + 1;
      if (p == ')') {
        closed = i < words.size();
        break;
      }
    } else {
      instr.notes.push_back(note(Severity::kWarning, words[i].pos,
                                 std::string("ignored '") + p + "' in the arguments",
                                 "',' between arguments", true));
      readArgument(words, arg_begin, i, lexicon, instr.constituents);
      arg_begin = i + 1;
    }
  }
  if (!closed && open) {
    instr.notes.push_back(note(Severity::kWarning, words.back().pos,
                               "')' missing at the end of the instruction", ")", true));
  }
  if (closed && i + 1 < words.size()) {
    instr.notes.push_back(note(Severity::kWarning, words[i + 1].pos,
                               "ignored text after ')'", "the end of the instruction", true));
  }
  return instr;
}

}  // namespace

std::vector<RawInstruction> readRil(std::string_view text, const Lexicon& lexicon) {
  std::vector<RawInstruction> out;
  PositionCursor cursor(text);
  std::vector<Word> words;
  size_t i = 0;
  while (i < text.size()) {
    const size_t begin = i;
    size_t content_end = std::string_view::npos;
    while (i < text.size() && text[i] != '\n' && text[i] != ';') {
      if (text[i] == '#') {
        content_end = i;
        while (i < text.size() && text[i] != '\n') ++i;
        break;
      }
      ++i;
    }
    size_t end = std::min(i, content_end);
    ++i;  // past the separator
    size_t first = begin;
    while (first < end && isSpace(text[first])) ++first;
    while (end > first && isSpace(text[end - 1])) --end;
    if (first == end) continue;
    const TextSpan span{static_cast<uint32_t>(first), static_cast<uint32_t>(end - first)};
    words.clear();
    tokenize(text, span, cursor, words);
    if (words.empty()) {  // only symbols the tokenizer drops
      RawInstruction instr;
      instr.span = span;
      instr.pos = cursor.at(span.offset);
      instr.problem = "not a RIL instruction";
      out.push_back(std::move(instr));
      continue;
    }
    out.push_back(readStatement(text, span, words, lexicon));
  }
  return out;
}

Language detectLanguage(std::string_view text) {
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (isSpace(c) || c == '\n' || c == ';') {
      ++i;
    } else {
      // "$GO(..." or a slip like "GO(...": RIL; anything else is prose.
      if (c == '$') return Language::kRil;
      size_t end = i;
      while (end < text.size() && std::isalpha(static_cast<unsigned char>(text[end]))) ++end;
      const std::string_view word = text.substr(i, end - i);
      while (end < text.size() && isSpace(text[end])) ++end;
      const bool call = end < text.size() && text[end] == '(';
      return call && commandFromString(word) ? Language::kRil : Language::kEnglish;
    }
  }
  return Language::kRil;
}

}  // namespace ril_interpreter
