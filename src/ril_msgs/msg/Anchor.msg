# An anchor alpha(t) = (symbol, percept, signature gamma) of landmark_anchoring: the link
# between a landmark symbol and the percepts that denote it, kept while the robot walks.
uint8 FOUND=0                # created by the latest frame that saw it
uint8 TRACKED=1              # seen again
uint8 LOST=2                 # not seen for ~lost_after seconds (kept: it may be reacquired)
uint8 REACQUIRED=3           # seen again after it was lost

int32 id
string frame_id              # its tf frame (child of odom): ~anchor_frame_prefix + id
string symbol                # the route symbol it grounds (LM3), "" if none
string name                  # lexicon landmark name
string feature_class
bool definite
uint8 state
float64[3] position          # m, in the header's frame (odom)
float64[9] covariance        # m^2, row-major
float64 confidence           # running mean of its percepts' confidences
float64 choice_confidence    # how sure the grounding of `symbol` is (1: no alternative)
string note                  # the latest choice or conflict report about it
string[] quality_names
float64[] signature          # gamma: running estimate of its knoxel
time first_seen
time last_seen
uint32 observations
uint32 times_lost
uint32 times_reacquired
string side                  # LEFT, RIGHT or AHEAD of the robot when last seen
float64 bearing              # rad, left positive
Percept percept              # the latest percept of it
