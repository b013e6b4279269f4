#include "landmark_anchoring/lexicon_models.h"

#include "ril_interpreter/lexicon.h"

namespace landmark_anchoring {

ModelLibrary loadLexiconModels(const std::string& lexicon_file, const std::string& models_dir) {
  const ril_interpreter::Lexicon lexicon = ril_interpreter::Lexicon::fromFile(lexicon_file);
  std::vector<ModelLibrary::Entry> entries;
  for (const ril_interpreter::LandmarkEntry& l : lexicon.landmarks()) {
    FeatureClass c;
    if (!featureClassFromString(ril_interpreter::toString(l.feature_class), &c))
      throw ModelError(lexicon_file, "landmark '" + l.name + "' has an unknown feature class");
    entries.push_back({l.name, c, l.appearance_model});
  }
  return ModelLibrary::load(models_dir, entries);
}

}  // namespace landmark_anchoring
