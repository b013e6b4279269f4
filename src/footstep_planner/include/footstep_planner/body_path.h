// The body path: OMPL's RRT-Connect in SE(2) for the standing footprint (both feet side by side
// and the space between them) against the distance map, then shortcut and B-spline smoothed by
// OMPL's PathSimplifier. RRT-Connect returns its first path within a few milliseconds, which
// suits a guide computed on every call; shortcutting brings it close to the shortest path of its
// homotopy class (RRT* would spend its whole budget converging). Seeded sampler and simplifier,
// fixed simplification steps: the same inputs give the same path.
#pragma once

#include <string>
#include <vector>

#include "footstep_planner/footstep_set.h"
#include "footstep_planner/grid_map.h"
#include "ode_humanoid_sim/footsteps.h"

namespace footstep_planner {

// Poses of the body (mid-point of the soles, heading) from start to goal, at most `spacing` m
// apart; empty, with the reason, when there is none within options.body_path_time.
std::vector<ode_humanoid_sim::Pose2> planBodyPath(const DistanceMap& map, const FootstepPlannerOptions& options,
                                                  const ode_humanoid_sim::Pose2& start,
                                                  const ode_humanoid_sim::Pose2& goal, std::string* reason,
                                                  double spacing = 0.05);

}  // namespace footstep_planner
