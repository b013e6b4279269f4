#include "ril_interpreter/text.h"

#include <cstring>

namespace ril_interpreter {
namespace {

bool isContinuationByte(unsigned char c) { return (c & 0xC0) == 0x80; }

// U+2019 RIGHT SINGLE QUOTATION MARK, the typographic apostrophe.
bool isTypographicApostrophe(std::string_view text, size_t i) {
  return i + 3 <= text.size() && text.compare(i, 3, "\xE2\x80\x99") == 0;
}

bool isWordByte(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         c == '\'' || c >= 0x80;
}

bool isPunctuation(char c) { return c != 0 && std::strchr("$(),|;.!?:", c) != nullptr; }

void appendNormalized(std::string_view word, std::string& out) {
  for (size_t i = 0; i < word.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(word[i]);
    if (c == '\'') continue;
    if (c == 0xE2 && isTypographicApostrophe(word, i)) {
      i += 2;
      continue;
    }
    out.push_back(c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : static_cast<char>(c));
  }
}

}  // namespace

SourcePos PositionCursor::at(uint32_t offset) {
  if (offset < offset_) {  // walking back: restart from the beginning
    offset_ = 0;
    pos_ = {1, 1};
  }
  for (; offset_ < offset && offset_ < text_.size(); ++offset_) {
    const unsigned char c = static_cast<unsigned char>(text_[offset_]);
    if (c == '\n') {
      ++pos_.line;
      pos_.column = 1;
    } else if (!isContinuationByte(c)) {
      ++pos_.column;
    }
  }
  return pos_;
}

void tokenize(std::string_view text, TextSpan span, PositionCursor& cursor,
              std::vector<Word>& out) {
  const size_t end = std::min<size_t>(text.size(), size_t{span.offset} + span.length);
  size_t i = span.offset;
  while (i < end) {
    const char c = text[i];
    if (isWordByte(static_cast<unsigned char>(c))) {
      const size_t begin = i;
      while (i < end && isWordByte(static_cast<unsigned char>(text[i]))) ++i;
      Word word;
      word.span = {static_cast<uint32_t>(begin), static_cast<uint32_t>(i - begin)};
      word.pos = cursor.at(word.span.offset);
      appendNormalized(text.substr(begin, i - begin), word.norm);
      if (!word.norm.empty()) out.push_back(std::move(word));
      continue;
    }
    if (isPunctuation(c)) {
      Word word;
      word.span = {static_cast<uint32_t>(i), 1};
      word.pos = cursor.at(word.span.offset);
      word.punct = c;
      out.push_back(std::move(word));
    }
    ++i;
  }
}

std::string normalizeWord(std::string_view word) {
  std::string out;
  appendNormalized(word, out);
  return out;
}

std::vector<std::string> normalizePhrase(std::string_view phrase) {
  std::vector<Word> words;
  PositionCursor cursor(phrase);
  tokenize(phrase, {0, static_cast<uint32_t>(phrase.size())}, cursor, words);
  std::vector<std::string> out;
  for (Word& w : words) {
    if (!w.punct) out.push_back(std::move(w.norm));
  }
  return out;
}

}  // namespace ril_interpreter
