#include "footstep_planner/planning_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace footstep_planner {
namespace {

// Unmarks in `mask` (a cell per canvas cell) every cell whose square overlaps `r`.
void keepFree(const ril_common::OccupancyGrid& canvas, const ril_common::Rectangle& r, cv::Mat* mask) {
  canvas.forEachCellUnder(r, [&](int ix, int iy) {
    mask->at<uint8_t>(iy, ix) = 0;
    return true;
  });
}

}  // namespace

ril_common::OccupancyGrid planningCanvas(const ril_common::OccupancyGrid* obstacles, const std::vector<ril_common::Pose2>& points,
                             double margin, double resolution, double clearance,
                             const std::vector<ril_common::Rectangle>& standing) {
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
  ril_common::OccupancyGrid canvas(int(ix1 - ix0), int(iy1 - iy0), r, ax + ix0 * r, ay + iy0 * r, ril_common::OccupancyGrid::kFree);
  if (!has_grid) return canvas;
  for (int iy = 0; iy < obstacles->height; ++iy)
    for (int ix = 0; ix < obstacles->width; ++ix)
      if (obstacles->at(ix, iy) == ril_common::OccupancyGrid::kOccupied) canvas.at(int(ix - ix0), int(iy - iy0)) = ril_common::OccupancyGrid::kOccupied;
  if (clearance > 0) {
    // Grown by a disc of the clearance's radius (cell centres within it).
    const int k = int(std::floor(clearance / r + 1e-9));
    cv::Mat disc(2 * k + 1, 2 * k + 1, CV_8U);
    for (int v = -k; v <= k; ++v)
      for (int u = -k; u <= k; ++u) disc.at<uint8_t>(v + k, u + k) = std::hypot(u, v) * r <= clearance + 1e-9;
    cv::Mat cells(canvas.height, canvas.width, CV_8S, canvas.cells.data());
    cv::Mat occupied = cells == ril_common::OccupancyGrid::kOccupied, grown;
    cv::dilate(occupied, grown, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
    for (const ril_common::Rectangle& foot : standing) keepFree(canvas, foot, &grown);
    cells.setTo(ril_common::OccupancyGrid::kOccupied, grown);
  }
  return canvas;
}

namespace {

bool samePose(const ril_common::Pose2& a, const ril_common::Pose2& b) {
  return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
}

ril_common::Pose2 midpoint(const ril_common::Pose2& a, const ril_common::Pose2& b) {
  return {(a.x + b.x) / 2, (a.y + b.y) / 2, std::atan2(std::sin(a.yaw) + std::sin(b.yaw), std::cos(a.yaw) + std::cos(b.yaw))};
}

}  // namespace

bool CanvasCache::serves(const Stance& stance, const ril_common::Pose2& start, const ril_common::Pose2& goal) const {
  const double m = margin_;
  const ril_common::OccupancyGrid& g = map_.grid();
  const auto covers = [&](const ril_common::Pose2& p) {
    return p.x - m >= g.origin_x && p.y - m >= g.origin_y && p.x + m <= g.origin_x + g.width * g.resolution &&
           p.y + m <= g.origin_y + g.height * g.resolution;
  };
  return valid_ && !map_.empty() && samePose(stance.left, stance_.left) && samePose(stance.right, stance_.right) &&
         covers(start) && covers(goal);
}

const ril_common::DistanceMap& CanvasCache::get(const ril_common::OccupancyGrid* obstacles, const Stance& stance,
                                                const ril_common::Pose2& goal, const FootChecker& feet) {
  const ril_common::Pose2 start = midpoint(stance.left, stance.right);
  if (!serves(stance, start, goal)) {
    const std::vector<ril_common::Rectangle> standing = {feet.footprint(stance.left, ril_common::Foot::kLeft),
                                                         feet.footprint(stance.right, ril_common::Foot::kRight)};
    map_ = ril_common::DistanceMap(planningCanvas(obstacles, {start, goal}, margin_, resolution_, clearance_, standing));
    valid_ = true;
    stance_ = stance;
  }
  return map_;
}

}  // namespace footstep_planner
