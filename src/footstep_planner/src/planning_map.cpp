#include "footstep_planner/planning_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace footstep_planner {

OccupancyGrid planningCanvas(const OccupancyGrid* obstacles, const std::vector<ode_humanoid_sim::Pose2>& points,
                             double margin, double resolution) {
  const bool has_grid = obstacles && obstacles->width > 0 && obstacles->height > 0;
  const double r = has_grid ? obstacles->resolution : resolution;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x - margin);
    y0 = std::min(y0, p.y - margin);
    x1 = std::max(x1, p.x + margin);
    y1 = std::max(y1, p.y + margin);
  }
  if (has_grid) {
    x0 = std::min(x0, obstacles->origin_x);
    y0 = std::min(y0, obstacles->origin_y);
    x1 = std::max(x1, obstacles->origin_x + obstacles->width * r);
    y1 = std::max(y1, obstacles->origin_y + obstacles->height * r);
  }
  if (!(x0 < x1 && y0 < y1)) return {};
  // Aligned with the obstacle grid's cells, so its cells copy over one to one.
  const double ax = has_grid ? obstacles->origin_x : 0.0, ay = has_grid ? obstacles->origin_y : 0.0;
  const long ix0 = std::lround(std::floor((x0 - ax) / r)), iy0 = std::lround(std::floor((y0 - ay) / r));
  const long ix1 = std::lround(std::ceil((x1 - ax) / r)), iy1 = std::lround(std::ceil((y1 - ay) / r));
  OccupancyGrid canvas(int(ix1 - ix0), int(iy1 - iy0), r, ax + ix0 * r, ay + iy0 * r, OccupancyGrid::kFree);
  if (!has_grid) return canvas;
  for (int iy = 0; iy < obstacles->height; ++iy)
    for (int ix = 0; ix < obstacles->width; ++ix)
      if (obstacles->at(ix, iy) == OccupancyGrid::kOccupied) canvas.at(int(ix - ix0), int(iy - iy0)) = OccupancyGrid::kOccupied;
  return canvas;
}

}  // namespace footstep_planner
