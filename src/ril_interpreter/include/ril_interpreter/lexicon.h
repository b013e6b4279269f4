// The lexicon: the interpreter's knowledge base of words, loaded from YAML
// (config/lexicon.yaml documents the format).
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ril_interpreter/text.h"
#include "ril_interpreter/types.h"

namespace ril_interpreter {

// Kinds of constituent an argument slot of Table 1 accepts (bit mask).
enum SlotKind : uint8_t {
  kSlotCount = 1,
  kSlotPre = 2,
  kSlotDirection = 4,
  kSlotLandmark = 8,
};

// Everything one word or phrase can mean. A phrase may have several meanings at once.
struct Meaning {
  int16_t direction = -1;    // index into Lexicon::directions()
  int16_t preposition = -1;  // index into Lexicon::prepositions()
  int16_t landmark = -1;     // index into Lexicon::landmarks()
  int16_t count = 0;         // > 0: a count
  int8_t verb = -1;          // English verb: the Command it expresses
  bool weak_verb = false;    // English "is": an instruction only with a landmark
  bool continuation = false;
  bool clause_break = false;
  bool until = false;
  bool destination = false;
  bool determiner = false;

  uint8_t slotKinds() const {
    return (count > 0 ? kSlotCount : 0) | (preposition >= 0 ? kSlotPre : 0) |
           (direction >= 0 ? kSlotDirection : 0) | (landmark >= 0 ? kSlotLandmark : 0);
  }
};

struct LandmarkEntry {
  std::string name;  // canonical, Fig. 4 spelling
  FeatureClass feature_class = FeatureClass::kShape;
  bool definite = true;
  std::string appearance_model;
};

struct PrepositionEntry {
  std::string name;      // canonical RIL spelling, e.g. BETWEEN
  std::string relation;  // TO, FROM, VIA, ALONG, AROUND, LOC
  RelationClass relation_class = RelationClass::kLocation;
  std::string region;    // "" = the instruction's direction or the command's default
  bool binary = false;   // takes two landmarks
  bool conjunction = false;
  bool side = false;     // English: only introduces a direction ("on your left")
};

// Table 1's longest syntax has 5 slots; the loader refuses more than this.
constexpr size_t kMaxSyntaxSlots = 8;

// One argument slot of a command's syntax, e.g. "[Pre1|Direction]".
struct SlotSpec {
  std::string name;  // as written in the syntax, e.g. "Pre1|Direction"
  uint8_t kinds = 0;
  bool optional = false;
  std::optional<Meaning> default_value;  // repairs a missing mandatory slot
};

struct CommandSpec {
  Command command = Command::kStart;
  std::string syntax_text;  // "$GO([Count], [Pre1|Direction], ...)"
  std::vector<SlotSpec> syntax;
  Action action = Action::kBeAt;
  bool opens_segment = false;
  std::string relation;       // default relation towards a landmark
  std::string free_relation;  // relation when no landmark is named ("" = relation)
  std::string region;         // default region
};

class LexiconError : public std::runtime_error {
 public:
  LexiconError(const std::string& file, int line, const std::string& reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string reason_;
};

class Lexicon {
 public:
  // Both throw LexiconError naming the file, the line and what is wrong.
  static Lexicon fromFile(const std::string& path);
  static Lexicon fromString(std::string_view yaml, const std::string& source_name);

  const CommandSpec& command(Command c) const { return commands_[static_cast<size_t>(c)]; }
  std::optional<Command> findCommand(std::string_view word) const;

  // The longest lexicon phrase that starts at words[begin] and ends before words[end];
  // returns its length in words (0: none) and its meaning. Numerals 1-99 are counts.
  size_t match(const std::vector<Word>& words, size_t begin, size_t end,
               const Meaning** meaning) const;

  const std::vector<LandmarkEntry>& landmarks() const { return landmarks_; }
  const std::vector<PrepositionEntry>& prepositions() const { return prepositions_; }
  const std::vector<std::string>& directions() const { return directions_; }
  // The meaning of a canonical entry alone, for constituents the English front end makes.
  Meaning directionMeaning(int index) const;
  Meaning prepositionMeaning(int index) const;
  Meaning landmarkMeaning(int index) const;
  std::optional<int> findLandmark(std::string_view canonical_name) const;
  std::optional<int> findPreposition(std::string_view canonical_name) const;
  std::optional<int> findDirection(std::string_view canonical_name) const;

  // Adds a phrase meaning; throws LexiconError if it contradicts an existing meaning.
  void addPhrase(std::string_view phrase, const Meaning& meaning, const std::string& file,
                 int line);

 private:
  struct Phrase {
    std::vector<std::string> rest;  // words after the first
    Meaning meaning;
  };
  Lexicon();

  std::array<CommandSpec, kCommandCount> commands_;
  std::vector<LandmarkEntry> landmarks_;
  std::vector<PrepositionEntry> prepositions_;
  std::vector<std::string> directions_;
  std::vector<std::string> article_words_;  // stripped from the front of landmark synonyms
  std::unordered_map<std::string, std::vector<Phrase>> phrases_;  // by first word
  std::array<Meaning, 100> numerals_;                             // numerals_[n].count == n

  friend class LexiconLoader;
};

}  // namespace ril_interpreter
