// The appearance models of every landmark of the interpreter's lexicon (its `appearance`
// names resolved in the models folder). ROS-free.
#pragma once

#include <string>

#include "landmark_anchoring/appearance.h"

namespace landmark_anchoring {

// Throws ModelError (a model missing or not agreeing with the lexicon) or
// ril_interpreter::LexiconError (a malformed lexicon).
ModelLibrary loadLexiconModels(const std::string& lexicon_file, const std::string& models_dir);

}  // namespace landmark_anchoring
