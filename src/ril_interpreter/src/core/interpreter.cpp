#include "ril_interpreter/interpreter.h"

#include <algorithm>
#include <climits>

#include "ril_interpreter/front_ends.h"

namespace ril_interpreter {
namespace {

constexpr size_t kMaxConstituents = 24;  // beyond that an instruction is certainly garbage
constexpr const char* kAnyInstruction =
    "$COMMAND(arguments), COMMAND one of START, STOP, BE, GO, CROSS, PASS, FOLLOW, ROTATE, TURN";

const char* kindName(uint8_t kinds) {
  if (kinds & kSlotLandmark) return "a Landmark";
  if (kinds & kSlotDirection) return "a Direction";
  if (kinds & kSlotPre) return "a Pre (preposition)";
  if (kinds & kSlotCount) return "a Count";
  return "nothing";
}

// The kind a constituent takes in a slot: the first of the slot's kinds it has.
SlotKind chooseKind(uint8_t kinds) {
  for (SlotKind k : {kSlotLandmark, kSlotDirection, kSlotPre, kSlotCount})
    if (kinds & k) return k;
  return kSlotLandmark;
}

int16_t valueOf(const Meaning& m, SlotKind kind) {
  switch (kind) {
    case kSlotCount: return m.count;
    case kSlotPre: return m.preposition;
    case kSlotDirection: return m.direction;
    case kSlotLandmark: return m.landmark;
  }
  return -1;
}

// Aligns constituents with the syntax slots in order (dynamic programming): first as few
// missing mandatory slots as possible, then as few ignored constituents as possible.
// match[i] becomes the slot of constituent i, or -1 if it is ignored.
void align(const uint8_t* kinds, size_t n, const std::vector<SlotSpec>& slots, int* match) {
  constexpr int kMissingCost = 1000;
  const size_t m = slots.size();
  std::array<int, (kMaxConstituents + 1) * (kMaxSyntaxSlots + 1)> cost{};
  const auto at = [&](size_t i, size_t j) -> int& { return cost[i * (m + 1) + j]; };
  for (size_t i = n + 1; i-- > 0;) {
    for (size_t j = m + 1; j-- > 0;) {
      if (i == n && j == m) continue;
      int best = INT_MAX;
      if (i < n && j < m && (kinds[i] & slots[j].kinds)) best = std::min(best, at(i + 1, j + 1));
      if (j < m) best = std::min(best, at(i, j + 1) + (slots[j].optional ? 0 : kMissingCost));
      if (i < n) best = std::min(best, at(i + 1, j) + 1);
      at(i, j) = best;
    }
  }
  size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && (kinds[i] & slots[j].kinds) && at(i, j) == at(i + 1, j + 1)) {
      match[i++] = static_cast<int>(j++);
    } else if (j < m && at(i, j) == at(i, j + 1) + (slots[j].optional ? 0 : kMissingCost)) {
      ++j;
    } else {
      match[i++] = -1;
    }
  }
}

RelationClass classOfRelation(std::string_view relation) {
  if (relation == "TO") return RelationClass::kGoal;
  if (relation == "FROM") return RelationClass::kSource;
  if (relation == "VIA") return RelationClass::kCourse;
  if (relation == "ALONG" || relation == "AROUND") return RelationClass::kShape;
  return RelationClass::kLocation;
}

bool isPositionAction(Action a) { return a == Action::kBeAt || a == Action::kView; }

// A relation group of an instruction: [Pre] [Direction] Landmark(s), as the slots give them.
struct Group {
  int pre = -1;
  int direction = -1;
  int landmark_count = 0;
  std::array<int, 2> landmarks{};
  bool empty() const { return pre < 0 && direction < 0 && landmark_count == 0; }
};

// Groups the fills: a Pre starts a group, a Direction or Landmark joins the open group
// unless it already has one (a binary Pre such as BETWEEN takes two landmarks, joined by AND).
std::vector<Group> groupFills(const std::vector<Fill>& fills, const Lexicon& lexicon,
                              uint32_t* count) {
  std::vector<Group> groups(1);
  for (const Fill& f : fills) {
    Group* g = &groups.back();
    const bool binary_open = g->pre >= 0 && lexicon.prepositions()[g->pre].binary &&
                             g->landmark_count == 1;
    switch (f.kind) {
      case kSlotCount:
        *count = static_cast<uint32_t>(f.value);
        break;
      case kSlotPre:
        if (lexicon.prepositions()[f.value].conjunction && binary_open) break;
        if (!g->empty()) g = &groups.emplace_back();
        g->pre = f.value;
        break;
      case kSlotDirection:
        if (g->direction >= 0) g = &groups.emplace_back();
        g->direction = f.value;
        break;
      case kSlotLandmark:
        if (g->landmark_count > 0 && !binary_open) g = &groups.emplace_back();
        g->landmarks[g->landmark_count++] = f.value;
        break;
    }
  }
  return groups;
}

class ScriptGenerator {
 public:
  ScriptGenerator(SymbolicRoute& route, const Lexicon& lexicon) : route_(route), lex_(lexicon) {}

  void add(uint32_t index) {
    const AnalysedInstruction& instr = route_.instructions[index];
    const CommandSpec& spec = lex_.command(*instr.command);
    if (spec.opens_segment) {
      segment_ = segment_ == 0 ? 1 : segment_ + 1;
    } else {
      segment_ = std::max<uint32_t>(segment_, 1);
    }
    uint32_t count = 0;
    const std::vector<Group> groups = groupFills(instr.fills, lex_, &count);
    SymbolicAction action = newAction(index, spec.action, *instr.command);
    action.count = count;
    for (const Group& g : groups) {
      if (g.direction >= 0 && action.direction < 0) action.direction = static_cast<int16_t>(g.direction);
    }
    for (const Group& g : groups) {
      if (g.empty() && groups.size() > 1) continue;
      RelationTerm term = relationOf(spec, g, count);
      count = 0;  // a count belongs to the first relation only
      if (spec.action == Action::kChOrient && term.relation_class == RelationClass::kLocation &&
          term.landmark_count > 0) {
        // "turn right at the crossroads": be at the crossroads, then turn.
        SymbolicAction at = newAction(index, Action::kBeAt, *instr.command);
        at.relations[at.relation_count++] = term;
        emit(at);
        continue;
      }
      if (action.relation_count < kMaxRelations) action.relations[action.relation_count++] = term;
    }
    if (action.relation_count == 0) {  // only located relations: turn on the spot
      action.relations[action.relation_count++] = relationOf(spec, Group{}, 0);
    }
    emit(action);
  }

 private:
  SymbolicAction newAction(uint32_t index, Action type, Command command) {
    SymbolicAction a;
    a.segment = segment_;
    a.action = type;
    a.command = command;
    a.instruction = index;
    return a;
  }

  void emit(SymbolicAction& a) {
    a.variable = isPositionAction(a.action) ? ++positions_ : ++paths_;
    a.rsys = ++rsys_;
    route_.segment_count = std::max(route_.segment_count, a.segment);
    route_.actions.push_back(a);
  }

  RelationTerm relationOf(const CommandSpec& spec, const Group& g, uint32_t count) {
    RelationTerm t;
    const PrepositionEntry* pre = g.pre >= 0 ? &lex_.prepositions()[g.pre] : nullptr;
    if (isPositionAction(spec.action)) {
      t.relation = spec.relation;
    } else if (pre) {
      t.relation = pre->relation;
    } else {
      t.relation = g.landmark_count > 0 || count > 0 ? spec.relation : spec.free_relation;
    }
    t.relation_class = pre && !isPositionAction(spec.action) ? pre->relation_class
                                                             : classOfRelation(t.relation);
    if (g.direction >= 0) {
      t.region = lex_.directions()[g.direction];
    } else if (pre && !pre->region.empty()) {
      t.region = pre->region;
    } else {
      t.region = spec.region;
    }
    for (int k = 0; k < g.landmark_count; ++k) t.landmarks[k] = symbolFor(g.landmarks[k]);
    t.landmark_count = static_cast<uint8_t>(g.landmark_count);
    t.count = count;
    return t;
  }

  // Definite landmarks keep their symbol when named again; indefinite ones get a new one.
  uint32_t symbolFor(int entry) {
    if (lex_.landmarks()[entry].definite) {
      for (const LandmarkSymbol& s : route_.landmarks)
        if (s.entry == entry) return s.number;
    }
    const uint32_t number = static_cast<uint32_t>(route_.landmarks.size()) + 1;
    route_.landmarks.push_back({number, static_cast<int16_t>(entry)});
    return number;
  }

  SymbolicRoute& route_;
  const Lexicon& lex_;
  uint32_t segment_ = 0, positions_ = 0, paths_ = 0, rsys_ = 0;
};

}  // namespace

AnalysedInstruction analyseInstruction(const RawInstruction& raw, std::string_view text,
                                       const Lexicon& lexicon, std::vector<Diagnostic>& out) {
  AnalysedInstruction result;
  result.span = raw.span;
  result.pos = raw.pos;
  result.command = raw.command;
  out.insert(out.end(), raw.notes.begin(), raw.notes.end());
  const bool noted = std::any_of(raw.notes.begin(), raw.notes.end(),
                                 [](const Diagnostic& d) { return d.severity >= Severity::kWarning; });
  if (!raw.command) {
    result.status = InstructionStatus::kSkipped;
    out.push_back({Severity::kError, raw.pos,
                   raw.problem + " ('" + std::string(raw.span.in(text).substr(0, 60)) +
                       "'); the instruction is skipped",
                   kAnyInstruction, false});
    return result;
  }
  const CommandSpec& spec = lexicon.command(*raw.command);
  const size_t n = std::min(raw.constituents.size(), kMaxConstituents);
  std::array<uint8_t, kMaxConstituents> kinds;
  for (size_t i = 0; i < n; ++i) kinds[i] = raw.constituents[i].meaning.slotKinds();
  std::array<int, kMaxConstituents> match;
  align(kinds.data(), n, spec.syntax, match.data());

  bool ignored = raw.constituents.size() > n;
  if (raw.constituents.size() > n) {
    out.push_back({Severity::kWarning, raw.constituents[n].pos,
                   "ignored " + std::to_string(raw.constituents.size() - n) +
                       " surplus arguments",
                   spec.syntax_text, true});
  }
  std::array<Fill, kMaxSyntaxSlots> by_slot;
  std::array<bool, kMaxSyntaxSlots> filled{};
  for (size_t i = 0; i < n; ++i) {
    const Constituent& c = raw.constituents[i];
    const std::string word(c.span.in(text));
    if (match[i] < 0) {
      ignored = true;
      const std::string why = kinds[i] == 0
                                  ? "not a word of the lexicon that an argument can be"
                                  : std::string(kindName(kinds[i])) + " does not fit here";
      out.push_back({Severity::kWarning, c.pos, "ignored '" + word + "': " + why,
                     spec.syntax_text, true});
      continue;
    }
    const SlotKind kind = chooseKind(kinds[i] & spec.syntax[match[i]].kinds);
    by_slot[match[i]] = {kind, valueOf(c.meaning, kind), c.pos, false};
    filled[match[i]] = true;
  }
  result.status = ignored || noted ? InstructionStatus::kRepaired : InstructionStatus::kOk;
  result.fills.reserve(spec.syntax.size());
  for (size_t j = 0; j < spec.syntax.size(); ++j) {
    const SlotSpec& slot = spec.syntax[j];
    if (filled[j]) {
      result.fills.push_back(by_slot[j]);
      continue;
    }
    if (slot.optional) continue;
    const std::string missing = std::string("$") + toString(*raw.command) + " is missing its " +
                                slot.name;
    if (slot.default_value) {
      const SlotKind kind = chooseKind(slot.default_value->slotKinds() & slot.kinds);
      result.fills.push_back({kind, valueOf(*slot.default_value, kind), raw.pos, true});
      if (result.status != InstructionStatus::kSkipped) result.status = InstructionStatus::kWrong;
      out.push_back({Severity::kError, raw.pos, missing + "; using the default", spec.syntax_text,
                     true});
    } else {
      result.status = InstructionStatus::kSkipped;
      out.push_back({Severity::kError, raw.pos, missing + "; the instruction is skipped",
                     spec.syntax_text, false});
    }
  }
  if (result.status == InstructionStatus::kSkipped) result.fills.clear();
  return result;
}

void generateScript(SymbolicRoute& route, const Lexicon& lexicon) {
  std::vector<Diagnostic>& diags = route.diagnostics;
  route.executable = true;
  if (route.instructions.empty()) {
    diags.push_back({Severity::kError, {}, "the route has no instructions",
                     "at least one instruction, e.g. $START(LEFT, TownHall)", false});
    route.executable = false;
    return;
  }
  for (size_t i = 1; i < route.instructions.size(); ++i) {
    const AnalysedInstruction& a = route.instructions[i - 1];
    const AnalysedInstruction& b = route.instructions[i];
    if (a.isWrong() && b.isWrong()) {
      diags.push_back({Severity::kError, b.pos,
                       "route refused: the instructions at lines " + std::to_string(a.pos.line) +
                           " and " + std::to_string(b.pos.line) +
                           " are both wrong, and two or more consecutive wrong instructions "
                           "cannot be executed",
                       "at most one wrong instruction in a row", false});
      route.executable = false;
      break;
    }
  }
  ScriptGenerator generator(route, lexicon);
  bool has_start = false, has_stop = false;
  for (uint32_t i = 0; i < route.instructions.size(); ++i) {
    const AnalysedInstruction& instr = route.instructions[i];
    if (instr.status == InstructionStatus::kSkipped) continue;
    has_start |= *instr.command == Command::kStart;
    has_stop |= *instr.command == Command::kStop;
    generator.add(i);
  }
  if (route.actions.empty()) {
    diags.push_back({Severity::kError, {}, "no instruction of the route could be analysed",
                     kAnyInstruction, false});
    route.executable = false;
    return;
  }
  if (!has_start)
    diags.push_back({Severity::kWarning, route.instructions.front().pos,
                     "the route has no $START: the start position is not confirmed",
                     "$START(...) as the first instruction", true});
  if (!has_stop)
    diags.push_back({Severity::kWarning, route.instructions.back().pos,
                     "the route has no $STOP: it ends after its last segment",
                     "$STOP(...) as the last instruction", true});
}

Interpreter::Interpreter(Lexicon lexicon, InterpreterOptions options)
    : lexicon_(std::move(lexicon)), options_(options) {}

SymbolicRoute Interpreter::interpret(std::string_view text, Language language) const {
  SymbolicRoute route;
  route.language = language == Language::kAuto ? detectLanguage(text) : language;
  route.text = std::string(text);
  if (text.size() > options_.max_text_bytes) {
    route.diagnostics.push_back(
        {Severity::kError, {},
         "route refused: it has " + std::to_string(text.size()) + " bytes",
         "at most " + std::to_string(options_.max_text_bytes) + " bytes", false});
    route.executable = false;
    return route;
  }
  const std::vector<RawInstruction> raw = route.language == Language::kEnglish
                                              ? readEnglish(route.text, lexicon_)
                                              : readRil(route.text, lexicon_);
  route.instructions.reserve(raw.size());
  for (const RawInstruction& r : raw)
    route.instructions.push_back(analyseInstruction(r, route.text, lexicon_, route.diagnostics));
  generateScript(route, lexicon_);
  return route;
}

}  // namespace ril_interpreter
