// The English noun phrases of every landmark of a lexicon file (its canonical name, lower case
// for an indefinite one, and its synonyms), so that generated English uses the words a person
// would.
#pragma once

#include <string>

#include "route_grounding/route_generator.h"

namespace route_grounding {

// GeneratorOptions with english_names from the lexicon YAML; throws YAML::Exception on a bad file.
GeneratorOptions lexiconGeneratorOptions(const std::string& lexicon_file);

}  // namespace route_grounding
