#include "route_grounding/lexicon_names.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>

namespace route_grounding {

GeneratorOptions lexiconGeneratorOptions(const std::string& lexicon_file) {
  GeneratorOptions o;
  for (const YAML::Node& l : YAML::LoadFile(lexicon_file)["landmarks"]) {
    const std::string name = l["name"].as<std::string>();
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    std::vector<std::string>& names = o.english_names[name];
    names.push_back(l["definite"].as<bool>() ? name : lower);  // "the Lidl", "a building"
    for (const YAML::Node& s : l["synonyms"]) names.push_back(s.as<std::string>());
  }
  return o;
}

}  // namespace route_grounding
