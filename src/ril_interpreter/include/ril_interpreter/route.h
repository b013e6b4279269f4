// Instructions and the symbolic route: what the front ends, the syntactic analysis and the
// symbolic generator hand to each other (ROS-free).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ril_interpreter/lexicon.h"
#include "ril_interpreter/types.h"

namespace ril_interpreter {

// One constituent of an instruction: a lexicon phrase, or a word the lexicon does not know.
struct Constituent {
  Meaning meaning;  // slotKinds() == 0: nothing an argument slot can take
  TextSpan span;
  SourcePos pos;
};

// An instruction as a front end produced it, before syntactic analysis.
struct RawInstruction {
  TextSpan span;  // the instruction's text (RIL statement or English clause)
  SourcePos pos;
  std::optional<Command> command;  // nullopt: no command could be recognised
  std::string problem;             // why not, when command is nullopt
  std::vector<Constituent> constituents;
  std::vector<Diagnostic> notes;   // the front end's own findings about this instruction
};

// A syntax slot filled by a constituent (or by the lexicon's default).
struct Fill {
  SlotKind kind = kSlotLandmark;
  int16_t value = 0;  // count, or index of the direction / preposition / landmark
  SourcePos pos;
  bool defaulted = false;
};

enum class InstructionStatus : uint8_t {
  kOk,
  kRepaired,  // constituents ignored; the rest of the instruction is used
  kWrong,     // a mandatory argument was missing and a default used
  kSkipped,   // wrong and not executable: nothing generated
};

struct AnalysedInstruction {
  TextSpan span;
  SourcePos pos;
  std::optional<Command> command;
  std::vector<Fill> fills;  // in syntax order
  InstructionStatus status = InstructionStatus::kOk;
  bool isWrong() const {
    return status == InstructionStatus::kWrong || status == InstructionStatus::kSkipped;
  }
};

constexpr int kMaxRelations = 3;

// REL(subject,REGION([NTH(count),]LM..,rsys)) of the script.
struct RelationTerm {
  std::string_view relation;  // views into the lexicon
  RelationClass relation_class = RelationClass::kLocation;
  std::string_view region;
  uint8_t landmark_count = 0;
  std::array<uint32_t, 2> landmarks{};  // landmark symbol numbers (LMn)
  uint32_t count = 0;
};

// LMn of the script: which lexicon landmark a symbol stands for.
struct LandmarkSymbol {
  uint32_t number = 0;
  int16_t entry = -1;  // index into Lexicon::landmarks()
};

// One line of the script, e.g. 3-!VIEW(x,p2);;LOC(p2,RIGHT(LM3,rsys5));;LM3( KarStadt,Symbol)
struct SymbolicAction {
  uint32_t segment = 0;
  Action action = Action::kBeAt;
  uint32_t variable = 0;  // n of pn (BE_AT, VIEW) or dn (GO, CH_ORIENT)
  uint32_t rsys = 0;
  Command command = Command::kStart;
  int16_t direction = -1;  // index into Lexicon::directions(), -1: none
  uint32_t count = 0;
  uint8_t relation_count = 0;
  std::array<RelationTerm, kMaxRelations> relations;
  uint32_t instruction = 0;  // index into SymbolicRoute::instructions

  char variablePrefix() const {
    return action == Action::kBeAt || action == Action::kView ? 'p' : 'd';
  }
  std::string variableName() const { return variablePrefix() + std::to_string(variable); }
};

struct SymbolicRoute {
  std::string text;
  Language language = Language::kRil;
  std::vector<AnalysedInstruction> instructions;
  std::vector<SymbolicAction> actions;
  std::vector<LandmarkSymbol> landmarks;  // landmarks[n - 1] is LMn
  std::vector<Diagnostic> diagnostics;
  bool executable = false;
  uint32_t segment_count = 0;

  std::string_view sourceOf(const SymbolicAction& a) const {
    return instructions[a.instruction].span.in(text);
  }
};

}  // namespace ril_interpreter
