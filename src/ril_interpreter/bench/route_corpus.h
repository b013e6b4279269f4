// Seeded generator of benchmark routes, shared by ril_bench and roundtrip_bench_node.
//
// RIL routes: $START(...), then random instructions of the other seven commands, then
// $STOP(...). The argument forms of each command are enumerated from the lexicon's own
// syntax (Table 1: every combination of the optional slots and of the kinds a slot accepts),
// keeping the forms in which every preposition introduces the landmark or direction that
// follows it and every second landmark has its own preposition. Arguments are drawn from
// lexicon.landmarks(), directions() and prepositions(); a binary preposition (BETWEEN) is
// used with its conjunction (AND) where a form has Pre, Landmark, Pre, Landmark. Every
// instruction is checked with readRil + analyseInstruction and drawn again if the analysis
// reports anything, so the corpus is valid by construction (rejections are counted).
//
// English routes: sentences from templates of the controlled English (docs/ril.md), one or
// two instructions each, with the lexicon's landmark names and directions, checked the same
// way with readEnglish.
#pragma once

#include <array>
#include <cctype>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ril_interpreter/front_ends.h"
#include "ril_interpreter/interpreter.h"
#include "ril_interpreter/lexicon.h"

namespace ril_bench {

// The RIL route of the paper's Fig. 2 (tests/data/golden/fig2_townhall_to_railway.ril).
inline constexpr const char* kFig2Ril =
    "$START(LEFT, TownHall)\n$GO(FORWARD, CrossRoads)\n$TURN(RIGHT)\n$GO(FORWARD)\n"
    "$PASS(KarStadt, RIGHT)\n$PASS(Lidl, LEFT)\n$BE(AT, CrossRoads)\n$GO(FORWARD)\n"
    "$PASS(Building, LEFT)\n$PASS(BurgerKing, RIGHT)\n$BE(AT, CrossRoads)\n$GO(FORWARD)\n"
    "$PASS(Building, RIGHT)\n$PASS(Parking, LEFT)\n$BE(AT, CrossRoads)\n$TURN(RIGHT)\n"
    "$GO(FORWARD)\n$STOP(LEFT, RailwayStation)\n";

// The same route in the paper's words (tests/data/golden/fig2_townhall_to_railway.en).
inline constexpr const char* kFig2English =
    "In this route, the robot is instructed to begin at a starting point with the town hall to "
    "its left. First, the robot has to move to the crossroads, and then it should turn right. "
    "Afterward, the robot is instructed to walk straight on, to pass the Karstadt store on its "
    "right, to pass the Lidl supermarket on its left, and to move to the next crossroads. Then "
    "it is to walk straight on, pass a building to the left, and the Burger King restaurant to "
    "the right, and go on until reaching the next crossroads. The next instructions include the "
    "robot's crossing of the street, going straight on, passing a building to the right, "
    "passing a parking place to the left, and then turning right at the next crossroads. "
    "Finally, the robot has to keep walking down the street until it is standing to the left of "
    "the railway station, which is determined as its destination.\n";

namespace ri = ril_interpreter;

class RouteGenerator {
 public:
  static constexpr uint32_t kDefaultSeed = 20240611;

  RouteGenerator(const ri::Lexicon& lexicon, uint32_t seed) : lex_(lexicon), rng_(seed) {
    for (size_t i = 0; i < lex_.prepositions().size(); ++i) {
      const ri::PrepositionEntry& p = lex_.prepositions()[i];
      if (p.conjunction) conjunctions_.push_back(static_cast<int>(i));
      else if (p.binary) binaries_.push_back(static_cast<int>(i));
      else prepositions_.push_back(static_cast<int>(i));
    }
    for (size_t i = 0; i < lex_.directions().size(); ++i) {
      const std::string& d = lex_.directions()[i];
      if (d == "LEFT" || d == "RIGHT") sides_.push_back(static_cast<int>(i));
    }
    if (lex_.landmarks().empty() || lex_.directions().empty() || prepositions_.empty())
      throw std::runtime_error("the lexicon needs landmarks, directions and prepositions");
    if (sides_.empty()) sides_.push_back(0);
    for (int c = 0; c < ri::kCommandCount; ++c) {
      enumerate(lex_.command(static_cast<ri::Command>(c)).syntax, 0, {}, forms_[c]);
      if (forms_[c].empty())
        throw std::runtime_error(std::string("no argument form of $") +
                                 ri::toString(static_cast<ri::Command>(c)));
    }
  }

  // A route of n >= 2 instructions, one per line: $START, n - 2 others, $STOP.
  std::string rilRoute(int n) {
    std::string out;
    for (int i = 0; i < n; ++i) {
      ri::Command c;
      if (i == 0) c = ri::Command::kStart;
      else if (i == n - 1 && n > 1) c = ri::Command::kStop;
      else c = kMiddle[pick(kMiddle.size())];
      out += rilInstruction(c);
      out += '\n';
    }
    return out;
  }

  // One valid instruction of command c, in one of its argument forms chosen at random.
  std::string rilInstruction(ri::Command c) {
    auto& forms = forms_[static_cast<size_t>(c)];
    for (int attempt = 0; attempt < 1000; ++attempt) {
      Form& form = forms[pick(forms.size())];
      std::string text = instantiate(c, form);
      if (valid(text, ri::Language::kRil)) {
        ++form.uses;
        return text;
      }
      ++rejected_;
    }
    throw std::runtime_error(std::string("cannot draw a valid $") + ri::toString(c));
  }

  // A controlled-English route of about n instructions (sentences of one or two).
  // A controlled-English route of n >= 2 instructions: a start sentence, sentences of one or
  // two instructions, a stop sentence.
  std::string englishRoute(int n) {
    int instructions = 0;
    std::string out = englishSentence(Part::kFirst, &instructions);
    for (int made = 1; made < n - 1; made += instructions)
      out += ' ' + englishSentence(made + 2 <= n - 1 ? Part::kMiddle : Part::kMiddleSingle,
                                   &instructions);
    out += ' ' + englishSentence(Part::kLast, &instructions);
    out += '\n';
    return out;
  }

  // Total number of argument forms per command, over all commands.
  size_t formCount() const {
    size_t n = 0;
    for (const auto& f : forms_) n += f.size();
    return n;
  }
  size_t formCount(ri::Command c) const { return forms_[static_cast<size_t>(c)].size(); }
  // Argument forms drawn at least once so far.
  size_t formsUsed() const {
    size_t n = 0;
    for (const auto& forms : forms_)
      for (const Form& f : forms) n += f.uses > 0;
    return n;
  }
  // Draws rejected by the check (and drawn again).
  uint64_t rejected() const { return rejected_; }

 private:
  struct Form {
    std::vector<ri::SlotKind> kinds;
    uint64_t uses = 0;
  };
  static constexpr std::array<ri::Command, 7> kMiddle = {
      ri::Command::kBe,     ri::Command::kGo,     ri::Command::kCross, ri::Command::kPass,
      ri::Command::kFollow, ri::Command::kRotate, ri::Command::kTurn};

  size_t pick(size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }
  template <typename T>
  const T& any(const std::vector<T>& v) {
    return v[pick(v.size())];
  }

  // All combinations of the optional slots and slot kinds, filtered by the pairing rules.
  void enumerate(const std::vector<ri::SlotSpec>& syntax, size_t j, std::vector<ri::SlotKind> so_far,
                 std::vector<Form>& out) {
    if (j == syntax.size()) {
      if (sensible(so_far)) out.push_back({so_far, 0});
      return;
    }
    if (syntax[j].optional) enumerate(syntax, j + 1, so_far, out);
    for (ri::SlotKind k : {ri::kSlotCount, ri::kSlotPre, ri::kSlotDirection, ri::kSlotLandmark}) {
      if (!(syntax[j].kinds & k)) continue;
      so_far.push_back(k);
      enumerate(syntax, j + 1, so_far, out);
      so_far.pop_back();
    }
  }

  static bool sensible(const std::vector<ri::SlotKind>& kinds) {
    int landmarks = 0;
    for (size_t i = 0; i < kinds.size(); ++i) {
      if (kinds[i] == ri::kSlotPre) {
        // A preposition introduces the landmark or direction right after it.
        if (i + 1 >= kinds.size() ||
            (kinds[i + 1] != ri::kSlotLandmark && kinds[i + 1] != ri::kSlotDirection))
          return false;
      }
      if (kinds[i] == ri::kSlotLandmark && ++landmarks > 1 &&
          (i == 0 || kinds[i - 1] != ri::kSlotPre))
        return false;  // a second landmark needs its own preposition
    }
    return true;
  }

  std::string instantiate(ri::Command c, const Form& form) {
    const auto& k = form.kinds;
    // Pre, Landmark, Pre, Landmark: sometimes "BETWEEN, A, AND, B".
    size_t binary_at = k.size();
    if (!binaries_.empty() && !conjunctions_.empty() && pick(4) == 0) {
      for (size_t i = 0; i + 3 < k.size(); ++i)
        if (k[i] == ri::kSlotPre && k[i + 1] == ri::kSlotLandmark && k[i + 2] == ri::kSlotPre &&
            k[i + 3] == ri::kSlotLandmark) {
          binary_at = i;
          break;
        }
    }
    std::string text = "$";
    text += ri::toString(c);
    text += '(';
    for (size_t i = 0; i < k.size(); ++i) {
      if (i) text += ", ";
      switch (k[i]) {
        case ri::kSlotCount:
          text += std::to_string(1 + pick(5));
          break;
        case ri::kSlotPre:
          if (i == binary_at) text += lex_.prepositions()[any(binaries_)].name;
          else if (i == binary_at + 2) text += lex_.prepositions()[any(conjunctions_)].name;
          else text += lex_.prepositions()[any(prepositions_)].name;
          break;
        case ri::kSlotDirection:
          text += lex_.directions()[pick(lex_.directions().size())];
          break;
        case ri::kSlotLandmark:
          text += lex_.landmarks()[pick(lex_.landmarks().size())].name;
          break;
      }
    }
    text += ')';
    return text;
  }

  // The analysis of `text` alone reports nothing and every instruction is kOk.
  bool valid(const std::string& text, ri::Language language) const {
    const std::vector<ri::RawInstruction> raw =
        language == ri::Language::kRil ? ri::readRil(text, lex_) : ri::readEnglish(text, lex_);
    if (raw.empty()) return false;
    std::vector<ri::Diagnostic> diags;
    for (const ri::RawInstruction& r : raw) {
      const ri::AnalysedInstruction a = ri::analyseInstruction(r, text, lex_, diags);
      if (a.status != ri::InstructionStatus::kOk) return false;
    }
    return diags.empty();
  }

  std::string landmark() { return lex_.landmarks()[pick(lex_.landmarks().size())].name; }
  std::string lower(std::string s) const {
    for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return s;
  }
  std::string direction() { return lower(lex_.directions()[pick(lex_.directions().size())]); }
  std::string side() { return lower(lex_.directions()[any(sides_)]); }

  enum class Part { kFirst, kMiddle, kMiddleSingle, kLast };

  std::string englishSentence(Part part, int* instructions) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      std::string s;
      int n = 1;
      if (part == Part::kFirst) {
        switch (pick(3)) {
          case 0: s = "Start at the " + landmark() + "."; break;
          case 1: s = "Start with the " + landmark() + " on your " + side() + "."; break;
          default: s = "Begin near the " + landmark() + "."; break;
        }
      } else if (part == Part::kLast) {
        switch (pick(2)) {
          case 0: s = "Stop at the " + landmark() + "."; break;
          default: s = "Stop with the " + landmark() + " on your " + side() + "."; break;
        }
      } else {
        switch (pick(part == Part::kMiddle ? 14 : 12)) {
          case 0: s = "Go " + direction() + "."; break;
          case 1: s = "Walk to the " + landmark() + "."; break;
          case 2: s = "Go " + direction() + " to the " + landmark() + "."; break;
          case 3: s = "Walk past the " + landmark() + "."; break;
          case 4: s = "Turn " + direction() + "."; break;
          case 5: s = "Turn " + side() + " at the " + landmark() + "."; break;
          case 6: s = "Pass the " + landmark() + " on your " + side() + "."; break;
          case 7: s = "Pass the " + landmark() + "."; break;
          case 8: s = "Cross the " + landmark() + "."; break;
          case 9: s = "Follow the " + landmark() + " to the " + landmark() + "."; break;
          case 10: s = "Rotate " + side() + " around the " + landmark() + "."; break;
          case 11: s = "You are now near the " + landmark() + "."; break;
          case 12:
            s = "Go " + direction() + ", then turn " + side() + ".";
            n = 2;
            break;
          default:
            s = "Walk to the " + landmark() + " and pass the " + landmark() + " on your " +
                side() + ".";
            n = 2;
            break;
        }
      }
      if (valid(s, ri::Language::kEnglish)) {
        *instructions = n;
        return s;
      }
      ++rejected_;
    }
    throw std::runtime_error("cannot draw a valid English sentence");
  }

  const ri::Lexicon& lex_;
  std::mt19937 rng_;
  std::vector<int> prepositions_, binaries_, conjunctions_, sides_;
  std::array<std::vector<Form>, ri::kCommandCount> forms_;
  uint64_t rejected_ = 0;
};

}  // namespace ril_bench
