#include "footstep_planner/planning_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace footstep_planner {
namespace {

// Unmarks in `mask` (a cell per canvas cell) every cell whose square overlaps `r`.
void keepFree(const OccupancyGrid& canvas, const Rectangle& r, cv::Mat* mask) {
  canvas.forEachCellUnder(r, [&](int ix, int iy) {
    mask->at<uint8_t>(iy, ix) = 0;
    return true;
  });
}

}  // namespace

OccupancyGrid planningCanvas(const OccupancyGrid* obstacles, const std::vector<ode_humanoid_sim::Pose2>& points,
                             double margin, double resolution, double clearance,
                             const std::vector<Rectangle>& standing) {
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
  if (clearance > 0) {
    // Grown by a disc of the clearance's radius (cell centres within it).
    const int k = int(std::floor(clearance / r + 1e-9));
    cv::Mat disc(2 * k + 1, 2 * k + 1, CV_8U);
    for (int v = -k; v <= k; ++v)
      for (int u = -k; u <= k; ++u) disc.at<uint8_t>(v + k, u + k) = std::hypot(u, v) * r <= clearance + 1e-9;
    cv::Mat cells(canvas.height, canvas.width, CV_8S, canvas.cells.data());
    cv::Mat occupied = cells == OccupancyGrid::kOccupied, grown;
    cv::dilate(occupied, grown, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
    for (const Rectangle& foot : standing) keepFree(canvas, foot, &grown);
    cells.setTo(OccupancyGrid::kOccupied, grown);
  }
  return canvas;
}

}  // namespace footstep_planner
