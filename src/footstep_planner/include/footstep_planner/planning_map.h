// The map the planner node plans on (ROS-free): the obstacle grid as far as it reaches, and
// beyond it free ground. The obstacle model only knows what the cameras have seen, and a
// DistanceMap treats everything outside its grid as occupied, so the grid is embedded into a
// canvas that covers the start, the goal and a margin around them.
#pragma once

#include <vector>

#include "footstep_planner/collision.h"
#include "footstep_planner/plan_execution.h"
#include "ril_common/footsteps.h"
#include "ril_common/grid_map.h"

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
ril_common::OccupancyGrid planningCanvas(const ril_common::OccupancyGrid* obstacles, const std::vector<ril_common::Pose2>& points,
                             double margin, double resolution, double clearance = 0.0,
                             const std::vector<ril_common::Rectangle>& standing = {});

// The distance map of the planning canvas, kept while it serves the next plan: made anew when
// the grid changed (invalidate), the feet stand elsewhere (their cells are kept free of the
// clearance), or the start (between the feet) or the goal comes within `margin` of its edge.
class CanvasCache {
 public:
  // margin, resolution, clearance: m, as planningCanvas's.
  CanvasCache(double margin, double resolution, double clearance)
      : margin_(margin), resolution_(resolution), clearance_(clearance) {}

  const ril_common::DistanceMap& get(const ril_common::OccupancyGrid* obstacles, const Stance& stance,
                                     const ril_common::Pose2& goal, const FootChecker& feet);
  void invalidate() { valid_ = false; }
  // The last map made (empty before the first).
  const ril_common::DistanceMap& last() const { return map_; }

 private:
  bool serves(const Stance& stance, const ril_common::Pose2& start, const ril_common::Pose2& goal) const;

  double margin_, resolution_, clearance_;
  ril_common::DistanceMap map_;
  bool valid_ = false;  // map_ is of the current grid
  Stance stance_;       // whose feet map_ keeps free
};

}  // namespace footstep_planner
