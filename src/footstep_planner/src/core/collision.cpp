#include "footstep_planner/collision.h"

#include <algorithm>
#include <cmath>

namespace footstep_planner {

using ril_common::Foot;
using ril_common::Pose2;

namespace {

// The distance at the cell holding (x, y), minus the largest error of taking that cell's centre
// for the point: a lower bound of the distance from (x, y) to the nearest occupied cell centre.
double clearance(const ril_common::DistanceMap& map, double x, double y) {
  int ix, iy;
  if (!map.grid().cellOf(x, y, &ix, &iy)) return -1;
  return map.distanceAtCell(ix, iy) - map.grid().resolution * M_SQRT1_2;
}

}  // namespace

bool RectangleChecker::free(const ril_common::DistanceMap& map, const Pose2& p) const {
  return free(map, p, std::cos(p.yaw), std::sin(p.yaw));
}

bool RectangleChecker::free(const ril_common::DistanceMap& map, const Pose2& p, double c, double s) const {
  const ril_common::OccupancyGrid& g = map.grid();
  // Off the map is occupied, but the distances near the border do not know it: corners inside.
  const double ex = g.origin_x + g.width * g.resolution, ey = g.origin_y + g.height * g.resolution;
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0}) {
      const double x = p.x + c * sx * hx_ - s * sy * hy_, y = p.y + s * sx * hx_ + c * sy * hy_;
      if (x < g.origin_x || y < g.origin_y || x >= ex || y >= ey) return false;
    }
  return freePart(map, p.x, p.y, c, s, hx_, hy_);
}

bool RectangleChecker::freePart(const ril_common::DistanceMap& map, double cx, double cy, double c, double s, double hx,
                                double hy) const {
  // An occupied cell's square overlaps the rectangle only if its centre is within half a cell
  // diagonal of it.
  const double cell_radius = map.grid().resolution * M_SQRT1_2;
  const double d = clearance(map, cx, cy);
  const double circumscribed = std::hypot(hx, hy), inscribed = std::min(hx, hy);
  if (d >= circumscribed + cell_radius) return true;
  if (accuracy_ == 0) return false;
  if (accuracy_ == 1) return d + 2 * cell_radius >= inscribed;
  if (d + 2 * cell_radius < inscribed) return false;  // an occupied centre lies inside
  if (std::max(hx, hy) <= 4 * map.grid().resolution) return freeCells(map, cx, cy, c, s, hx, hy);
  // Split along the longer side (two halves), or into quarters when nearly square.
  if (hx > 1.5 * hy)
    return freePart(map, cx + c * hx / 2, cy + s * hx / 2, c, s, hx / 2, hy) &&
           freePart(map, cx - c * hx / 2, cy - s * hx / 2, c, s, hx / 2, hy);
  if (hy > 1.5 * hx)
    return freePart(map, cx - s * hy / 2, cy + c * hy / 2, c, s, hx, hy / 2) &&
           freePart(map, cx + s * hy / 2, cy - c * hy / 2, c, s, hx, hy / 2);
  for (const double sx : {-0.5, 0.5})
    for (const double sy : {-0.5, 0.5})
      if (!freePart(map, cx + c * sx * hx - s * sy * hy, cy + s * sx * hx + c * sy * hy, c, s, hx / 2, hy / 2))
        return false;
  return true;
}

bool RectangleChecker::freeCells(const ril_common::DistanceMap& map, double cx, double cy, double c, double s, double hx,
                                 double hy) {
  return map.grid().forEachCellUnder(cx, cy, c, s, hx, hy,
                                     [&](int ix, int iy) { return map.distanceAtCell(ix, iy) > 0; });
}

FootChecker::FootChecker(const FootstepPlannerOptions& o)
    : shift_x_(o.origin_shift_x),
      shift_y_(o.origin_shift_y),
      half_x_(o.foot_size_x / 2),
      half_y_(o.foot_size_y / 2),
      inscribed_(std::min(o.foot_size_x, o.foot_size_y) / 2),
      rect_(o.foot_size_x / 2, o.foot_size_y / 2, o.collision_check) {}

Pose2 FootChecker::centre(const Pose2& sole, Foot foot) const {
  return ril_common::compose(sole, {shift_x_, foot == Foot::kLeft ? shift_y_ : -shift_y_, 0});
}

}  // namespace footstep_planner
