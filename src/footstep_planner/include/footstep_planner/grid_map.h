// 2-D maps of the ground for the planners (ROS-free): an occupancy grid laid out as
// map_server and nav_msgs/OccupancyGrid lay it out, the map_server file format (PGM/PNG +
// YAML, as humanoid_navigation's maps), and the Euclidean distance to the nearest obstacle.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace footstep_planner {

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

  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  int8_t at(int ix, int iy) const { return cells[size_t(iy) * width + ix]; }
  int8_t& at(int ix, int iy) { return cells[size_t(iy) * width + ix]; }
  // The cell holding point (x, y); false (and the cell it would be) outside the grid.
  bool cellOf(double x, double y, int* ix, int* iy) const;
  double cellCentreX(int ix) const { return origin_x + (ix + 0.5) * resolution; }
  double cellCentreY(int iy) const { return origin_y + (iy + 0.5) * resolution; }
};

// Reads a map_server map: the YAML (image, resolution, origin [x, y, yaw], negate,
// occupied_thresh, free_thresh; mode trinary) and the image it names (relative to the YAML's
// folder). Throws ode_humanoid_sim::InputError naming the file and the field at fault.
OccupancyGrid loadMapServerMap(const std::string& yaml_path);
// Writes a map_server map (PGM next to the YAML, same stem) that loadMapServerMap and
// map_server read back cell for cell.
void saveMapServerMap(const OccupancyGrid& grid, const std::string& yaml_path);

// The Euclidean distance from every cell centre to the nearest occupied cell centre (unknown
// counts as free), in metres. Outside the grid everything counts as occupied (distance 0).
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

}  // namespace footstep_planner
