// Basic vocabulary of the route instruction interpreter (ROS-free).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ril_interpreter {

// The nine commands of RIL (Table 1 of the paper).
enum class Command : uint8_t { kStart, kStop, kBe, kGo, kCross, kPass, kFollow, kRotate, kTurn };
constexpr int kCommandCount = 9;

// The four primitives of the symbolic script (CRIL-like, Fig. 4).
enum class Action : uint8_t { kBeAt, kGo, kView, kChOrient };

enum class FeatureClass : uint8_t { kShape, kColor, kSymbol, kTexture };

// Classes of spatial relations named by the paper.
enum class RelationClass : uint8_t { kGoal, kSource, kCourse, kShape, kLocation };

enum class Language : uint8_t { kAuto, kRil, kEnglish };

enum class Severity : uint8_t { kInfo = 0, kWarning = 1, kError = 2 };

const char* toString(Command command);
const char* toString(Action action);
const char* toString(FeatureClass feature_class);
const char* toString(RelationClass relation_class);
const char* toString(Language language);
const char* toString(Severity severity);

// Case-insensitive parsing of the names above; nullopt when the name is not one of them.
std::optional<Command> commandFromString(std::string_view name);
std::optional<Action> actionFromString(std::string_view name);
std::optional<FeatureClass> featureClassFromString(std::string_view name);
std::optional<RelationClass> relationClassFromString(std::string_view name);
std::optional<Language> languageFromString(std::string_view name);

// 1-based position in the route text; column counts characters (UTF-8 code points).
struct SourcePos {
  uint32_t line = 0;
  uint32_t column = 0;
};

// A byte range of the route text.
struct TextSpan {
  uint32_t offset = 0;
  uint32_t length = 0;
  std::string_view in(std::string_view text) const { return text.substr(offset, length); }
};

struct Diagnostic {
  Severity severity = Severity::kInfo;
  SourcePos pos;  // {0, 0}: the route as a whole
  std::string message;
  std::string expected;
  bool repaired = false;
};

}  // namespace ril_interpreter
