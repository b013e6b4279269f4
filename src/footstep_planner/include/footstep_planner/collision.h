// Rectangles (feet, the standing footprint) against a DistanceMap. A rectangle collides when an
// occupied cell's square may overlap it, or when it leaves the map. Fast tests first: the
// distance at its centre against its circumscribed and inscribed radii; only a rectangle near
// an obstacle is split (quadtree-like, as humanoid_navigation's accuracy 2) until its pieces are small
// enough to test the occupied cells under them one by one.
#pragma once

#include "footstep_planner/footstep_set.h"
#include "ril_common/grid_map.h"
#include "ril_common/footsteps.h"

namespace footstep_planner {

class RectangleChecker {
 public:
  // A rectangle 2 half_x by 2 half_y (m) around its centre; accuracy as accuracy/collision_check.
  RectangleChecker(double half_x, double half_y, int accuracy = 2) : hx_(half_x), hy_(half_y), accuracy_(accuracy) {}
  // Is the rectangle centred at `centre` (its x axis along centre.yaw) free on `map`?
  bool free(const ril_common::DistanceMap& map, const ril_common::Pose2& centre) const;
  // The same with cos and sin of centre.yaw given (the search's lattice headings, tabled).
  bool free(const ril_common::DistanceMap& map, const ril_common::Pose2& centre, double c, double s) const;

 private:
  bool freePart(const ril_common::DistanceMap& map, double cx, double cy, double c, double s, double hx, double hy) const;
  static bool freeCells(const ril_common::DistanceMap& map, double cx, double cy, double c, double s, double hx, double hy);
  double hx_, hy_;
  int accuracy_;
};

// The feet of a footstep set on a map.
class FootChecker {
 public:
  explicit FootChecker(const FootstepPlannerOptions& o);
  bool free(const ril_common::DistanceMap& map, const ril_common::Pose2& sole, ril_common::Foot foot) const {
    return rect_.free(map, centre(sole, foot));
  }
  // The same with cos and sin of sole.yaw given: the same result as free(map, sole, foot).
  bool free(const ril_common::DistanceMap& map, const ril_common::Pose2& sole, ril_common::Foot foot, double c, double s) const {
    return rect_.free(map, centre(sole, foot, c, s), c, s);
  }
  // The centre of the foot's rectangle (origin shift mirrored for the right foot).
  ril_common::Pose2 centre(const ril_common::Pose2& sole, ril_common::Foot foot) const;
  // The same with cos and sin of sole.yaw given (sole.yaw in (-pi, pi]: compose's result).
  ril_common::Pose2 centre(const ril_common::Pose2& sole, ril_common::Foot foot, double c, double s) const {
    const double dy = foot == ril_common::Foot::kLeft ? shift_y_ : -shift_y_;
    return {sole.x + c * shift_x_ - s * dy, sole.y + s * shift_x_ + c * dy, sole.yaw};
  }
  // The foot's rectangle on the ground.
  ril_common::Rectangle footprint(const ril_common::Pose2& sole, ril_common::Foot foot) const {
    const ril_common::Pose2 c = centre(sole, foot);
    return {c.x, c.y, c.yaw, half_x_, half_y_};
  }
  double inscribedRadius() const { return inscribed_; }

 private:
  double shift_x_, shift_y_, half_x_, half_y_, inscribed_;
  RectangleChecker rect_;
};

}  // namespace footstep_planner
