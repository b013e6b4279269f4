#include "ril_interpreter/types.h"

#include <array>
#include <cctype>

namespace ril_interpreter {
namespace {

constexpr std::array<const char*, kCommandCount> kCommandNames = {
    "START", "STOP", "BE", "GO", "CROSS", "PASS", "FOLLOW", "ROTATE", "TURN"};
constexpr std::array<const char*, 4> kActionNames = {"BE_AT", "GO", "VIEW", "CH_ORIENT"};
constexpr std::array<const char*, 4> kFeatureClassNames = {"Shape", "Color", "Symbol", "Texture"};
constexpr std::array<const char*, 5> kRelationClassNames = {"goal", "source", "course", "shape",
                                                            "location"};
constexpr std::array<const char*, 3> kLanguageNames = {"auto", "ril", "en"};
constexpr std::array<const char*, 3> kSeverityNames = {"info", "warning", "error"};

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

template <typename Enum, size_t N>
std::optional<Enum> fromNames(const std::array<const char*, N>& names, std::string_view name) {
  for (size_t i = 0; i < N; ++i) {
    if (equalsIgnoreCase(names[i], name)) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

}  // namespace

const char* toString(Command v) { return kCommandNames[static_cast<size_t>(v)]; }
const char* toString(Action v) { return kActionNames[static_cast<size_t>(v)]; }
const char* toString(FeatureClass v) { return kFeatureClassNames[static_cast<size_t>(v)]; }
const char* toString(RelationClass v) { return kRelationClassNames[static_cast<size_t>(v)]; }
const char* toString(Language v) { return kLanguageNames[static_cast<size_t>(v)]; }
const char* toString(Severity v) { return kSeverityNames[static_cast<size_t>(v)]; }

std::optional<Command> commandFromString(std::string_view n) {
  return fromNames<Command>(kCommandNames, n);
}
std::optional<Action> actionFromString(std::string_view n) {
  return fromNames<Action>(kActionNames, n);
}
std::optional<FeatureClass> featureClassFromString(std::string_view n) {
  return fromNames<FeatureClass>(kFeatureClassNames, n);
}
std::optional<RelationClass> relationClassFromString(std::string_view n) {
  return fromNames<RelationClass>(kRelationClassNames, n);
}
std::optional<Language> languageFromString(std::string_view n) {
  if (equalsIgnoreCase(n, "english")) return Language::kEnglish;
  return fromNames<Language>(kLanguageNames, n);
}

}  // namespace ril_interpreter
