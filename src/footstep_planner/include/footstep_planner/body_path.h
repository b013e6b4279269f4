// The body path: OMPL's RRT-Connect in SE(2) for the standing footprint (both feet side by side
// and the space between them) against the distance map, then shortcut and B-spline smoothed by
// OMPL's PathSimplifier. RRT-Connect returns its first path within a few hundred iterations
// (milliseconds), which suits a guide computed on every call; shortcutting brings it close to the
// shortest path of its homotopy class (RRT* would spend its whole budget converging). Seeded
// sampler and simplifier, a bound in iterations (body_path/iterations), fixed simplification
// steps: the same inputs give the same path on any machine.
#pragma once

#include <string>
#include <vector>

#include "footstep_planner/footstep_set.h"
#include "ril_common/grid_map.h"
#include "ril_common/footsteps.h"

namespace footstep_planner {

// Poses of the body (mid-point of the soles, heading) from start to goal, at most `spacing` m
// apart; empty, with the reason, when RRT-Connect finds none within options.body_path_iterations.
std::vector<ril_common::Pose2> planBodyPath(const ril_common::DistanceMap& map, const FootstepPlannerOptions& options,
                                                  const ril_common::Pose2& start,
                                                  const ril_common::Pose2& goal, std::string* reason,
                                                  double spacing = 0.05);

}  // namespace footstep_planner
