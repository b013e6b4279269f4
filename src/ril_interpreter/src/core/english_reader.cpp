// The controlled-English front end (docs/ril.md, "Controlled English"): sentences -> clauses
// -> one RIL instruction per clause, with the discourse rules that join clauses into the
// segments of a route description.
#include <algorithm>
#include <optional>

#include "ril_interpreter/front_ends.h"

namespace ril_interpreter {
namespace {

// A lexicon phrase (or unknown word) of the text.
struct Item {
  const Meaning* meaning = nullptr;  // nullptr: unknown word or punctuation
  char punct = 0;
  TextSpan span;
  SourcePos pos;
};

struct LandmarkPhrase {
  int pre = -1;
  int landmark = -1;
  SourcePos pos;
  TextSpan span;
};

// What one clause says, independent of its neighbours.
struct Clause {
  TextSpan span;
  SourcePos pos;
  bool until = false;  // the clause followed "until"
  std::optional<Command> verb;
  bool weak_verb = false;
  bool continuation = false;
  bool destination = false;
  int count = 0;
  int direction = -1;
  SourcePos direction_pos;
  TextSpan direction_span;
  std::vector<LandmarkPhrase> landmarks;
};

// An instruction the discourse rules decided on.
struct Reading {
  Command command = Command::kGo;
  Clause clause;
};

std::vector<Item> itemsOf(std::string_view text, const Lexicon& lexicon) {
  std::vector<Word> words;
  PositionCursor cursor(text);
  tokenize(text, {0, static_cast<uint32_t>(text.size())}, cursor, words);
  std::vector<Item> items;
  for (size_t i = 0; i < words.size();) {
    const Meaning* meaning = nullptr;
    size_t length = words[i].punct ? 0 : lexicon.match(words, i, words.size(), &meaning);
    if (length == 0) {
      items.push_back({nullptr, words[i].punct, words[i].span, words[i].pos});
      ++i;
      continue;
    }
    const Word& last = words[i + length - 1];
    items.push_back({meaning, 0,
                     {words[i].span.offset,
                      last.span.offset + last.span.length - words[i].span.offset},
                     words[i].pos});
    i += length;
  }
  return items;
}

bool endsSentence(char p) { return p == '.' || p == '!' || p == '?' || p == ';' || p == ':'; }

class ClauseReader {
 public:
  explicit ClauseReader(const Lexicon& lexicon) : lex_(lexicon) {}

  // Splits the items into clauses at punctuation, clause breaks and "until".
  std::vector<Clause> split(const std::vector<Item>& items) {
    std::vector<Clause> clauses;
    size_t begin = 0;
    bool until = false;
    for (size_t i = 0; i <= items.size(); ++i) {
      const Item* it = i < items.size() ? &items[i] : nullptr;
      const bool boundary =
          !it || it->punct == ',' || endsSentence(it->punct) ||
          (it->meaning && it->meaning->until) ||
          (it->meaning && it->meaning->clause_break && !betweenOpen(items, begin, i));
      if (!boundary) continue;
      if (i > begin) {
        Clause c = read(items, begin, i);
        c.until = until;
        clauses.push_back(std::move(c));
      }
      until = it && it->meaning && it->meaning->until;
      begin = i + 1;
    }
    return clauses;
  }

 private:
  // "between the Lidl and the Karstadt": the 'and' belongs to BETWEEN.
  bool betweenOpen(const std::vector<Item>& items, size_t begin, size_t end) const {
    int landmarks = -1;
    for (size_t i = begin; i < end; ++i) {
      const Meaning* m = items[i].meaning;
      if (!m) continue;
      if (m->preposition >= 0 && lex_.prepositions()[m->preposition].binary) landmarks = 0;
      else if (m->landmark >= 0 && landmarks >= 0) ++landmarks;
    }
    return landmarks == 1;
  }

  Clause read(const std::vector<Item>& items, size_t begin, size_t end) const {
    Clause c;
    c.pos = items[begin].pos;
    const Item& last = items[end - 1];
    c.span = {items[begin].span.offset,
              last.span.offset + last.span.length - items[begin].span.offset};
    int pending_pre = -1;
    int pending_count = 0;
    for (size_t i = begin; i < end; ++i) {
      const Meaning* m = items[i].meaning;
      if (!m || (m->verb >= 0 && c.verb)) {  // an unknown word breaks a preposition's reach
        pending_pre = -1;
        pending_count = 0;
        continue;
      }
      if (m->continuation) {
        c.continuation = true;
        if (!c.verb) c.verb = Command::kGo;
        continue;
      }
      if (m->verb >= 0) {
        c.verb = static_cast<Command>(m->verb);
        pending_pre = -1;
        continue;
      }
      if (m->weak_verb) {
        c.weak_verb = true;
        continue;
      }
      if (m->destination) {
        c.destination = true;
        continue;
      }
      if (m->landmark >= 0) {
        c.landmarks.push_back({pending_pre, m->landmark, items[i].pos, items[i].span});
        pending_pre = -1;
        pending_count = 0;
        continue;
      }
      if (m->direction >= 0) {
        if (c.direction < 0) {
          c.direction = m->direction;
          c.direction_pos = items[i].pos;
          c.direction_span = items[i].span;
          c.count = pending_count;
        }
        // "on your left", "to the right of": the preposition only introduces the side.
        pending_pre = -1;
        pending_count = 0;
        continue;
      }
      if (m->count > 0) {
        pending_count = m->count;
        continue;
      }
      if (m->preposition >= 0) {
        if (!lex_.prepositions()[m->preposition].conjunction) pending_pre = m->preposition;
        continue;
      }
      // determiners keep the pending preposition and count
    }
    return c;
  }

  const Lexicon& lex_;
};

bool isPosition(Command c) {
  return c == Command::kStart || c == Command::kStop || c == Command::kBe;
}

// The discourse rules that join clauses into a route (docs/ril.md lists them).
class Discourse {
 public:
  explicit Discourse(const Lexicon& lexicon)
      : lex_(lexicon),
        forward_(*lexicon.findDirection("FORWARD")),
        street_(lexicon.findLandmark("Street").value_or(-1)) {}

  void add(const Clause& c) {
    if (c.destination && !c.verb && c.landmarks.empty()) {
      markDestination();
      return;
    }
    std::optional<Command> command = c.verb;
    if (c.until) {
      command = command == Command::kStop ? Command::kStop : Command::kBe;
    } else if (!command && c.weak_verb && !c.landmarks.empty()) {
      command = Command::kBe;
    } else if (!command && !c.landmarks.empty() && last_verb_) {
      command = last_verb_;  // "..., and the Burger King restaurant to the right"
    }
    if (!command) {
      if (!c.landmarks.empty()) unread_.push_back(c);
      return;
    }
    if (!c.until) last_verb_ = command;
    Reading r{*command, c};
    if (c.destination && isPosition(r.command)) r.command = Command::kStop;
    switch (r.command) {
      case Command::kGo: addGo(r); break;
      case Command::kCross: addCross(r); break;
      default: emit(r);
    }
  }

  // Clauses that named a landmark but no verb, with nothing to borrow one from.
  const std::vector<Clause>& unread() const { return unread_; }

  std::vector<Reading> finish() {
    if (std::none_of(readings_.begin(), readings_.end(),
                     [](const Reading& r) { return r.command == Command::kStop; }))
      markDestination();  // the description ends where the robot is to stand
    return std::move(readings_);
  }

 private:
  bool isPlainForward(const Clause& c) const {
    return c.landmarks.empty() && c.count == 0 && (c.direction < 0 || c.direction == forward_);
  }

  static bool isGoal(const LandmarkPhrase& l, const Lexicon& lex) {
    return l.pre < 0 || lex.prepositions()[l.pre].relation_class == RelationClass::kGoal;
  }

  void addGo(Reading& r) {
    const Clause& c = r.clause;
    if (open_go_ && c.direction < 0 && c.count == 0 && c.landmarks.size() == 1 &&
        isGoal(c.landmarks[0], lex_)) {
      // "walk straight on, pass ..., and move to the next crossroads": the walk ends there.
      r.command = Command::kBe;
      r.clause.landmarks[0].pre = -1;
      emit(r);
      return;
    }
    if (isPlainForward(c) && (open_go_ && c.continuation)) return;  // "go on", "keep walking"
    if (isPlainForward(c) && last_is_plain_go_) return;  // the same straight walk, told again
    emit(r);
  }

  void addCross(Reading& r) {
    const Clause& c = r.clause;
    if (c.landmarks.size() == 1 && c.landmarks[0].landmark == street_ && c.direction < 0) {
      // "cross the street" at a junction: go straight over it.
      r.command = Command::kGo;
      r.clause.landmarks.clear();
      r.clause.direction = forward_;
      r.clause.direction_pos = c.pos;
      r.clause.direction_span = c.span;
    }
    emit(r);
  }

  // A walk with an end of its own: a landmark it goes to (a FOLLOW's first landmark is the one
  // it follows). A crossing is not: the walk goes on beyond it ("cross the street, pass ...,
  // and walk on until the next crossroads").
  bool hasEnd(const Reading& r) const {
    if (r.command == Command::kCross) return false;
    const std::vector<LandmarkPhrase>& ls = r.clause.landmarks;
    for (size_t i = r.command == Command::kFollow && ls.size() > 1 ? 1 : 0; i < ls.size(); ++i)
      if (r.command == Command::kFollow ? ls[i].pre >= 0 && isGoal(ls[i], lex_) : isGoal(ls[i], lex_)) return true;
    return false;
  }

  void emit(const Reading& r) {
    const Command c = r.command;
    last_is_plain_go_ = c == Command::kGo && isPlainForward(r.clause);
    // Rule 1 ends only a walk that has no end of its own: "go to the crossroads, walk to the
    // Lidl" is two walks.
    if (c == Command::kGo || c == Command::kCross || c == Command::kFollow) open_go_ = !hasEnd(r);
    else if (c != Command::kPass) open_go_ = false;
    readings_.push_back(r);
  }

  void markDestination() {
    for (auto it = readings_.rbegin(); it != readings_.rend(); ++it) {
      if (it->command == Command::kBe) it->command = Command::kStop;
      if (isPosition(it->command) || it->command != Command::kPass) return;
    }
  }

  const Lexicon& lex_;
  const int forward_;
  const int street_;
  std::vector<Reading> readings_;
  std::vector<Clause> unread_;
  std::optional<Command> last_verb_;
  bool open_go_ = false;
  bool last_is_plain_go_ = false;
};

// The constituents of a reading in the order of its command's syntax (Table 1).
RawInstruction toInstruction(const Reading& r, const Lexicon& lexicon) {
  const Clause& c = r.clause;
  RawInstruction instr;
  instr.span = c.span;
  instr.pos = c.pos;
  instr.command = r.command;
  auto& out = instr.constituents;
  if (c.count > 0) {
    Meaning m;
    m.count = static_cast<int16_t>(c.count);
    out.push_back({m, c.direction_span, c.direction_pos});
  }
  const auto direction = [&] {
    if (c.direction >= 0)
      out.push_back({lexicon.directionMeaning(c.direction), c.direction_span, c.direction_pos});
  };
  const auto landmark = [&](const LandmarkPhrase& l, bool with_pre) {
    if (with_pre && l.pre >= 0) out.push_back({lexicon.prepositionMeaning(l.pre), l.span, l.pos});
    out.push_back({lexicon.landmarkMeaning(l.landmark), l.span, l.pos});
  };
  const bool has_direction = c.direction >= 0;
  switch (r.command) {
    case Command::kPass:
      for (size_t i = 0; i < c.landmarks.size(); ++i) {
        landmark(c.landmarks[i], true);
        if (i == 0) direction();
      }
      if (c.landmarks.empty()) direction();
      break;
    case Command::kFollow:
      // [Landmark1], Pre, Landmark2: a preposition before the first of two binds nothing; a
      // lone landmark is Landmark2 ("follow the road to the Lidl", "follow it to the Lidl").
      for (size_t i = 0; i < c.landmarks.size(); ++i) landmark(c.landmarks[i], i > 0 || c.landmarks.size() == 1);
      break;
    default: {
      direction();
      for (size_t i = 0; i < c.landmarks.size(); ++i) {
        // The direction fills Pre1|Direction; a goal "to" beside it says nothing more.
        const LandmarkPhrase& l = c.landmarks[i];
        const bool redundant_to = i == 0 && has_direction && l.pre >= 0 &&
                                  lexicon.prepositions()[l.pre].relation_class ==
                                      RelationClass::kGoal &&
                                  lexicon.prepositions()[l.pre].region.empty();
        landmark(l, !redundant_to);
      }
      // "reaching the crossroads": a position without a direction is AT the landmark.
      if (isPosition(r.command) && !has_direction && !c.landmarks.empty() &&
          c.landmarks[0].pre < 0) {
        const int at = *lexicon.findPreposition("AT");
        out.insert(out.begin(), {lexicon.prepositionMeaning(at), c.landmarks[0].span,
                                 c.landmarks[0].pos});
      }
    }
  }
  return instr;
}

}  // namespace

std::vector<RawInstruction> readEnglish(std::string_view text, const Lexicon& lexicon) {
  const std::vector<Item> items = itemsOf(text, lexicon);
  ClauseReader reader(lexicon);
  Discourse discourse(lexicon);
  for (const Clause& c : reader.split(items)) discourse.add(c);
  std::vector<RawInstruction> out;
  for (const Reading& r : discourse.finish()) out.push_back(toInstruction(r, lexicon));
  for (const Clause& c : discourse.unread()) {
    RawInstruction instr;
    instr.span = c.span;
    instr.pos = c.pos;
    instr.problem = "no route verb in this clause";
    out.push_back(std::move(instr));
  }
  std::stable_sort(out.begin(), out.end(), [](const RawInstruction& a, const RawInstruction& b) {
    return a.span.offset < b.span.offset;
  });
  return out;
}

}  // namespace ril_interpreter
