// Rectangles (feet, the standing footprint) against a DistanceMap. A rectangle collides when an
// occupied cell's square may overlap it, or when it leaves the map. Fast tests first: the
// distance at its centre against its circumscribed and inscribed radii; only a rectangle near
// an obstacle is split (quadtree-like, as humanoid_navigation's accuracy 2) until its pieces are small
// enough to test the occupied cells under them one by one.
#pragma once

#include "footstep_planner/footstep_set.h"
#include "footstep_planner/grid_map.h"
#include "ode_humanoid_sim/footsteps.h"

namespace footstep_planner {

class RectangleChecker {
 public:
  // A rectangle 2 half_x by 2 half_y (m) around its centre; accuracy as accuracy/collision_check.
  RectangleChecker(double half_x, double half_y, int accuracy = 2) : hx_(half_x), hy_(half_y), accuracy_(accuracy) {}
  // Is the rectangle centred at `centre` (its x axis along centre.yaw) free on `map`?
  bool free(const DistanceMap& map, const ode_humanoid_sim::Pose2& centre) const;

 private:
  bool freePart(const DistanceMap& map, double cx, double cy, double c, double s, double hx, double hy) const;
  static bool freeCells(const DistanceMap& map, double cx, double cy, double c, double s, double hx, double hy);
  double hx_, hy_;
  int accuracy_;
};

// The feet of a footstep set on a map.
class FootChecker {
 public:
  explicit FootChecker(const FootstepPlannerOptions& o);
  bool free(const DistanceMap& map, const ode_humanoid_sim::Pose2& sole, ode_humanoid_sim::Foot foot) const {
    return rect_.free(map, centre(sole, foot));
  }
  // The centre of the foot's rectangle (origin shift mirrored for the right foot).
  ode_humanoid_sim::Pose2 centre(const ode_humanoid_sim::Pose2& sole, ode_humanoid_sim::Foot foot) const;
  // The foot's rectangle on the ground.
  Rectangle footprint(const ode_humanoid_sim::Pose2& sole, ode_humanoid_sim::Foot foot) const {
    const ode_humanoid_sim::Pose2 c = centre(sole, foot);
    return {c.x, c.y, c.yaw, half_x_, half_y_};
  }
  double inscribedRadius() const { return inscribed_; }

 private:
  double shift_x_, shift_y_, half_x_, half_y_, inscribed_;
  RectangleChecker rect_;
};

}  // namespace footstep_planner
