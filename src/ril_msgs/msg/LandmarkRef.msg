# A landmark symbol of the symbolic script (LM1, LM2, ... of the paper's Fig. 4).
string id                # "LM3"
string name              # canonical lexicon name, e.g. "KarStadt"
string feature_class     # Shape, Color, Symbol or Texture
bool definite            # true: a unique object (TownHall); false: one of many alike (CrossRoads)
string appearance_model  # the lexicon's reference to the appearance model used by anchoring
