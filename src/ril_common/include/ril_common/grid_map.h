// 2-D maps of the ground for the planners (ROS-free): an occupancy grid laid out as
// map_server and nav_msgs/OccupancyGrid lay it out, the map_server file format (PGM/PNG +
// YAML, as humanoid_navigation's maps), and the Euclidean distance to the nearest obstacle.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace ril_common {

// A rectangle on the ground: its centre and heading (its x axis), its half sizes (m, rad).
struct Rectangle {
  double x, y, yaw;
  double half_x, half_y;
};

// Cell (ix, iy) covers [origin_x + ix r, origin_x + (ix + 1) r) x [origin_y + iy r, ...),
// r = resolution; row iy = 0 is the lowest y (map_server's image is stored top row first,
// so the loader flips it). Values as nav_msgs/OccupancyGrid: kFree, kOccupied, kUnknown.
struct OccupancyGrid {
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;
  static constexpr int8_t kUnknown = -1;

  double resolution = 0.01;               // m per cell side
  double origin_x = 0.0, origin_y = 0.0;  // m: the outer corner of cell (0, 0)
  int width = 0, height = 0;              // cells
  std::vector<int8_t> cells;              // width * height, row-major from iy = 0

  OccupancyGrid() = default;
  OccupancyGrid(int w, int h, double res, double ox, double oy, int8_t fill = kFree)
      : resolution(res), origin_x(ox), origin_y(oy), width(w), height(h), cells(size_t(w) * h, fill) {}

  // An obstacle for the planners: kOccupied (costmap_2d's lethal threshold; a scale-mode map's
  // partial occupancies 1..99 and unknown cells count as free).
  static bool isObstacle(int8_t value) { return value >= kOccupied; }

  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  int8_t at(int ix, int iy) const { return cells[size_t(iy) * width + ix]; }
  int8_t& at(int ix, int iy) { return cells[size_t(iy) * width + ix]; }
  // The cell holding point (x, y); false (and the cell it would be) outside the grid.
  bool cellOf(double x, double y, int* ix, int* iy) const;
  double cellCentreX(int ix) const { return origin_x + (ix + 0.5) * resolution; }
  double cellCentreY(int iy) const { return origin_y + (iy + 0.5) * resolution; }
  // Calls visit(ix, iy) for each cell whose square overlaps the rectangle of half sizes hx, hy
  // (m) centred at (cx, cy), its x axis along (c, s) = (cos, sin) of its heading, until visit
  // returns false (then false). Separating axes along the rectangle's sides: a square overlaps
  // if its centre lies within the rectangle grown by the square's half extent along each normal.
  template <class Visit>
  bool forEachCellUnder(double cx, double cy, double c, double s, double hx, double hy, Visit visit) const;
  template <class Visit>
  bool forEachCellUnder(const Rectangle& r, Visit visit) const {
    return forEachCellUnder(r.x, r.y, std::cos(r.yaw), std::sin(r.yaw), r.half_x, r.half_y, visit);
  }
};

template <class Visit>
bool OccupancyGrid::forEachCellUnder(double cx, double cy, double c, double s, double hx, double hy,
                                     Visit visit) const {
  const double r = resolution, e = r / 2 * (std::abs(c) + std::abs(s));
  const double bx = std::abs(c) * hx + std::abs(s) * hy, by = std::abs(s) * hx + std::abs(c) * hy;
  const int x0 = std::max(0, int(std::floor((cx - bx - origin_x) / r)));
  const int x1 = std::min(width - 1, int(std::floor((cx + bx - origin_x) / r)));
  const int y0 = std::max(0, int(std::floor((cy - by - origin_y) / r)));
  const int y1 = std::min(height - 1, int(std::floor((cy + by - origin_y) / r)));
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) {
      const double px = cellCentreX(ix) - cx, py = cellCentreY(iy) - cy;
      if (std::abs(c * px + s * py) < hx + e && std::abs(-s * px + c * py) < hy + e && !visit(ix, iy)) return false;
    }
  return true;
}

// Reads a map_server map: the YAML (image, resolution, origin [x, y, yaw], negate,
// occupied_thresh, free_thresh; optional mode trinary (default) / scale / raw, read as
// map_server reads them) and the image it names (PGM or PNG, relative to the YAML's folder).
// Only yaw 0 is supported. Throws ril_common::InputError naming the file and the field
// at fault.
OccupancyGrid loadMapServerMap(const std::string& yaml_path);
// Writes a map_server map as map_saver does (PGM next to the YAML, same stem: free (0..25)
// 254, occupied (65..100) 0, the rest unknown 205; thresholds 0.65 / 0.196) that
// loadMapServerMap and map_server read back cell for cell. Throws InputError on a write error.
void saveMapServerMap(const OccupancyGrid& grid, const std::string& yaml_path);

// The Euclidean distance from every cell centre to the nearest obstacle cell centre
// (OccupancyGrid::isObstacle; unknown counts as free), in metres (cv::distanceTransform, exact
// L2). Outside the grid everything counts as occupied: distance 0 there, and a cell's
// distance is at most the one to the nearest cell centre just outside the grid.
class DistanceMap {
 public:
  DistanceMap() = default;
  explicit DistanceMap(OccupancyGrid grid);

  double distance(double x, double y) const;  // m, nearest cell; 0 in an occupied cell or outside
  double distanceAtCell(int ix, int iy) const { return dist_[size_t(iy) * grid_.width + ix]; }
  const OccupancyGrid& grid() const { return grid_; }
  bool empty() const { return grid_.width == 0 || grid_.height == 0; }

 private:
  OccupancyGrid grid_;
  std::vector<float> dist_;
};

}  // namespace ril_common
