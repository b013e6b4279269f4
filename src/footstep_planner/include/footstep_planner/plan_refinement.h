// Off-lattice refinement of a footstep plan (search/refine). The search's steps lie on its state
// grid and are the set's displacements snapped to it: its optimum weaves (steps shorter than the
// bounds allow, turning back and forth), because the straight steps between two lattice states
// are rarely in the set. The refinement keeps the start and the closing stance and improves the
// steps between them, each change checked like a step of the search (foot/max/..., step_range,
// foot/min_separation; the moved foot free on the map) and, besides, the two feet's rectangles apart:
//   - drop a pair of steps: the remaining steps of a window of the plan respaced evenly along
//     each foot's track, kept when every changed step is valid and the plan is cheaper;
//   - move a single sole (a pattern search in x, y and heading, from 2 cm down to 1 mm) while
//     that lowers the cost of its two steps.
// The plan only gets cheaper (the step cost as the search's), and its steps stay in order and
// alternate. Deterministic: the same plan and map give the same result.
#pragma once

#include <vector>

#include "footstep_planner/collision.h"
#include "footstep_planner/footstep_set.h"
#include "ril_common/grid_map.h"
#include "ril_common/footsteps.h"

namespace footstep_planner {

struct RefinementStats {
  int pairs_removed = 0;  // pairs of steps dropped
  int moves = 0;          // single soles moved
};

// Refines `steps` (in order, alternating feet, the first from the stance `left`, `right`; the
// last two are the closing stance and stay). Durations are left as they are: the caller sets
// them. Plans with fewer than three steps, or not alternating, are left unchanged.
RefinementStats refinePlan(const FootstepPlannerOptions& options, const FootChecker& feet, const ril_common::DistanceMap& map,
                           const ril_common::Pose2& left, const ril_common::Pose2& right,
                           std::vector<ril_common::Footstep>* steps);

}  // namespace footstep_planner
