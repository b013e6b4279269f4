// The footstep set and the foot, in the shape of humanoid_navigation's footstep_planner
// configuration (footsteps/x, footsteps/y, footsteps/theta arrays; foot/size, foot/separation,
// foot/origin_shift, foot/max/step/..., step_cost, ...; metres and radians), so that its
// published ASIMO and NAO sets load unchanged; and the options of the search.
#pragma once

#include <string>
#include <vector>

#include "ode_humanoid_sim/footsteps.h"

namespace footstep_planner {

struct FootstepPlannerOptions;

// Loads a humanoid_navigation-shaped YAML (see config/). Throws ode_humanoid_sim::InputError
// naming the file and key.
FootstepPlannerOptions loadFootstepPlannerOptions(const std::string& yaml_path);

}  // namespace footstep_planner
