# A landmark percept (pi_i of the paper): a region of the left stereo image recognised as a
# landmark of the lexicon by landmark_anchoring, located by stereo.
string name                  # the lexicon landmark it was recognised as: KarStadt, Building, CrossRoads, ...
string feature_class         # Shape, Color, Symbol or Texture
bool definite
bool weak                    # a candidate only (confidence below acceptance), kept to resolve ambiguity
float64 confidence           # [0, 1]: membership of its knoxel in g(name)
string runner_up             # the second best landmark of its class ("" if none)
float64 runner_up_confidence
# The region in the left image (pixels) and the pixel the percept stands for.
int32 x
int32 y
int32 width
int32 height
float64 u
float64 v
bool truncated               # the region reaches the image border
# The knoxel h(measurement): one value per quality dimension of the conceptual space
# (hue_correlation, sift_matches, size_m, shape_match, texture_match); NaN: not measured.
string[] quality_names
float64[] knoxel
# Stereo localisation, in the frame of the enclosing message's header (odom).
bool localised
float64[3] position          # m
float64[9] covariance        # m^2, row-major
float64 distance             # m from the left camera
float64 bearing              # rad from the robot's heading, left positive
string side                  # LEFT, RIGHT or AHEAD
int32 stereo_points          # matched points on the region's plane
