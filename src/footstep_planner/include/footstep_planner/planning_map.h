// The map the planner node plans on (ROS-free): the obstacle grid as far as it reaches, and
// beyond it free ground. The obstacle model only knows what the cameras have seen, and a
// DistanceMap treats everything outside its grid as occupied, so the grid is embedded into a
// canvas that covers the start, the goal and a margin around them.
#pragma once

#include <vector>

#include "footstep_planner/grid_map.h"
#include "ode_humanoid_sim/footsteps.h"

namespace footstep_planner {

// A grid at `resolution` (m) covering every point of `points` with `margin` (m) around it
// and the whole of `obstacles` (if given: then at its resolution and aligned with its cells);
// its occupied cells stay occupied, everything else (free, unknown, unseen) is free. With
// `clearance` > 0 (m), every cell whose centre lies within it of an occupied cell's centre is
// occupied too: the feet then keep that far from obstacles (the legs and arms swing beyond
// the soles' outline). The clearance does not grow into the cells under `standing` (where the
// feet stand now, as costmap_2d's footprint clearing): an obstacle seen better since the robot
// stopped beside it does not wall in a robot that is already there, whose next steps keep the
// clearance; an occupied cell under a foot stays occupied.
OccupancyGrid planningCanvas(const OccupancyGrid* obstacles, const std::vector<ode_humanoid_sim::Pose2>& points,
                             double margin, double resolution, double clearance = 0.0,
                             const std::vector<Rectangle>& standing = {});

}  // namespace footstep_planner
