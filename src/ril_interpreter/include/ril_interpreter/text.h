// Splitting route text into words, with their positions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ril_interpreter/types.h"

namespace ril_interpreter {

// A word or a punctuation mark of the route text.
struct Word {
  TextSpan span;
  SourcePos pos;
  std::string norm;  // lower case, apostrophes dropped; empty for punctuation
  char punct = 0;    // one of $ ( ) , | ; . ! ? : for punctuation, else 0
};

// Line/column of byte offsets, computed incrementally: queries in increasing offset order
// cost O(distance walked), so a whole route is positioned in one pass.
class PositionCursor {
 public:
  explicit PositionCursor(std::string_view text) : text_(text) {}
  SourcePos at(uint32_t offset);

 private:
  std::string_view text_;
  uint32_t offset_ = 0;
  SourcePos pos_{1, 1};
};

// Appends the words of text[span] to out. Letters, digits, apostrophes and non-ASCII bytes
// make words; hyphens and other symbols separate them.
void tokenize(std::string_view text, TextSpan span, PositionCursor& cursor, std::vector<Word>& out);

// The normal form used for lexicon look-up: ASCII lower case, apostrophes dropped.
std::string normalizeWord(std::string_view word);

// Splits a lexicon phrase into normalized words ("McDonald's restaurant" -> mcdonalds, restaurant).
std::vector<std::string> normalizePhrase(std::string_view phrase);

}  // namespace ril_interpreter
