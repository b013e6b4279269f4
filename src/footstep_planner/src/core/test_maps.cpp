#include "footstep_planner/test_maps.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace footstep_planner {
namespace test_maps {
namespace {

constexpr double kSide = 4.0;  // m, the width and height of the 4 m x 4 m maps

// Paints boxes (m, in the map's frame) into an image whose row iy and column ix are the grid's
// cells, with cv::fillConvexPoly (sub-cell corners: 4 fractional bits).
class Painter {
 public:
  Painter(double resolution, double ox, double oy, int8_t fill, double width = kSide, double height = kSide)
      : res_(resolution), ox_(ox), oy_(oy), w_(width), h_(height),
        img_(int(std::lround(height / resolution)), int(std::lround(width / resolution)), CV_8SC1,
             cv::Scalar(fill)) {}

  void box(double cx, double cy, double sx, double sy, int8_t value, double yaw = 0.0) {
    constexpr int kShift = 4;
    const double c = std::cos(yaw), s = std::sin(yaw);
    cv::Point corners[4];
    const double signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
      const double dx = signs[k][0] * sx / 2, dy = signs[k][1] * sy / 2;
      // cell (ix, iy) has its centre at pixel coordinate (ix, iy)
      const double px = (cx + c * dx - s * dy - ox_) / res_ - 0.5;
      const double py = (cy + s * dx + c * dy - oy_) / res_ - 0.5;
      corners[k] = cv::Point(int(std::lround(px * (1 << kShift))), int(std::lround(py * (1 << kShift))));
    }
    cv::fillConvexPoly(img_, corners, 4, cv::Scalar(value), cv::LINE_8, kShift);
  }
  // A box given by its extent [x0, x1] x [y0, y1].
  void extent(double x0, double y0, double x1, double y1, int8_t value) {
    box((x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0, value);
  }
  // Walls of `thickness` along the map's border.
  void border(double thickness) {
    extent(ox_, oy_, ox_ + w_, oy_ + thickness, ril_common::OccupancyGrid::kOccupied);
    extent(ox_, oy_ + h_ - thickness, ox_ + w_, oy_ + h_, ril_common::OccupancyGrid::kOccupied);
    extent(ox_, oy_, ox_ + thickness, oy_ + h_, ril_common::OccupancyGrid::kOccupied);
    extent(ox_ + w_ - thickness, oy_, ox_ + w_, oy_ + h_, ril_common::OccupancyGrid::kOccupied);
  }

  ril_common::OccupancyGrid grid() const {
    ril_common::OccupancyGrid g(img_.cols, img_.rows, res_, ox_, oy_);
    for (int iy = 0; iy < img_.rows; ++iy)
      for (int ix = 0; ix < img_.cols; ++ix) g.at(ix, iy) = img_.at<int8_t>(iy, ix);
    return g;
  }

 private:
  double res_, ox_, oy_, w_, h_;
  cv::Mat img_;
};

constexpr int8_t kFree = ril_common::OccupancyGrid::kFree;
constexpr int8_t kOccupied = ril_common::OccupancyGrid::kOccupied;

// Uniform in [lo, hi) from the raw generator (std::uniform_real_distribution's algorithm is
// left to the library; mt19937's output is not).
double uniform(std::mt19937& rng, double lo, double hi) { return lo + (hi - lo) * (rng() / 4294967296.0); }

}  // namespace

ril_common::OccupancyGrid corridor(double resolution) {
  Painter p(resolution, 0.0, 0.0, kOccupied);
  p.extent(0.1, 0.1, 0.9, 3.9, kFree);
  p.extent(0.1, 3.1, 3.9, 3.9, kFree);
  p.extent(3.1, 0.1, 3.9, 3.9, kFree);
  return p.grid();
}

ril_common::OccupancyGrid narrowGap(double resolution) {
  Painter p(resolution, 0.0, 0.0, kFree);
  p.border(0.05);
  p.extent(0.0, 1.95, 2.75, 2.05, kOccupied);
  p.extent(3.25, 1.95, kSide, 2.05, kOccupied);
  return p.grid();
}

std::vector<std::pair<double, double>> clutterKeepClear() {
  return {{0.4, 0.4}, {3.6, 3.6}, {0.4, 3.6}, {3.6, 0.4}, {2.0, 0.4}, {2.0, 3.6}};
}

ril_common::OccupancyGrid clutter(double resolution, unsigned seed, int boxes) {
  constexpr double kClearance = 0.45;  // m from a keep-clear spot to a box's circumcircle
  Painter p(resolution, 0.0, 0.0, kFree);
  p.border(0.05);
  std::mt19937 rng(seed);
  const auto keep_clear = clutterKeepClear();
  for (int placed = 0; placed < boxes;) {
    const double cx = uniform(rng, 0.2, kSide - 0.2), cy = uniform(rng, 0.2, kSide - 0.2);
    const double sx = uniform(rng, 0.1, 0.4), sy = uniform(rng, 0.1, 0.4);
    const double yaw = uniform(rng, -M_PI, M_PI);
    const double radius = std::hypot(sx, sy) / 2;
    bool clear = true;
    for (const auto& [kx, ky] : keep_clear) clear = clear && std::hypot(cx - kx, cy - ky) > radius + kClearance;
    if (!clear) continue;
    p.box(cx, cy, sx, sy, kOccupied, yaw);
    ++placed;
  }
  return p.grid();
}

ril_common::OccupancyGrid cityBlocks(double resolution) {
  // generate_city.py's defaults: pitch P, street width W, pavement 0.075 P, footprint P - W - 2 pavement.
  constexpr double P = 2.0, W = 0.8, kFootprint = P - W - 2 * 0.075 * P;
  Painter p(resolution, 2.5, 0.5, kFree);
  // Block B(bx, by) is centred at ((bx + 0.5) P, (by + 0.5) P); B(2,1) is the Parking lot.
  for (const auto& [bx, by] : {std::pair{1, 0}, {2, 0}, {1, 1}})
    p.box((bx + 0.5) * P, (by + 0.5) * P, kFootprint, kFootprint, kOccupied);
  p.box(1.5 * P, P + W / 4, 0.3 * P, W / 2 - 0.02, kOccupied);  // O1
  for (const double dy : {-0.2 * P, 0.0, 0.2 * P}) p.box(3 * P + W / 4, 1.5 * P + dy, 0.14, 0.14, kOccupied);  // O2
  p.box(2.5 * P, 2 * P, 0.15 * P, W / 4, kOccupied);  // O3
  return p.grid();
}

ril_common::OccupancyGrid roomWalls(double resolution) {
  Painter p(resolution, 0.0, 0.0, kFree);
  p.border(0.05);
  p.extent(1.30, 2.30, 1.40, kSide, kOccupied);  // from the north wall down to y = 2.3
  p.extent(2.40, 0.00, 2.50, 1.60, kOccupied);   // from the south wall up to y = 1.6
  p.extent(2.90, 3.00, kSide, 3.10, kOccupied);  // from the east wall west to x = 2.9
  return p.grid();
}

ril_common::OccupancyGrid empty(double resolution) { return Painter(resolution, -kSide / 2, -kSide / 2, kFree).grid(); }

ril_common::OccupancyGrid sWalls(double resolution) {
  constexpr double kWidth = 10.0, kHeight = 6.0;
  Painter p(resolution, 0.0, 0.0, kFree, kWidth, kHeight);
  p.border(0.1);
  p.extent(3.25, 0.0, 3.35, kHeight - 1.5, kOccupied);  // open 1.5 m at the north
  p.extent(6.65, 1.5, 6.75, kHeight, kOccupied);        // open 1.5 m at the south
  return p.grid();
}

namespace {

// `walls` walls across a width x height room (thickness 0.1 m) at even spacing along x, each
// with one gap of `gap` m (alternately in the southern and northern part of the wall, its place
// within that part seeded), and `boxes` seeded boxes of 0.2-0.6 m sides kept `clear` m from the
// walls' gaps and the corners (where the queries start and end).
ril_common::OccupancyGrid staggered(double resolution, double width, double height, int walls, double gap,
                                    int boxes, unsigned seed) {
  Painter p(resolution, 0.0, 0.0, kFree, width, height);
  p.border(0.1);
  std::mt19937 rng(seed);
  std::vector<std::pair<double, double>> keep = {{1.0, 1.0}, {width - 1.0, height - 1.0}, {1.0, height - 1.0},
                                                 {width - 1.0, 1.0}};
  std::vector<double> wall_x;
  for (int k = 1; k <= walls; ++k) {
    const double x = width * k / (walls + 1);
    const bool south = k % 2 == 1;
    const double lo = south ? 0.1 : height / 2, hi = south ? height / 2 - gap : height - 0.1 - gap;
    const double y = uniform(rng, lo, hi);
    p.extent(x - 0.05, 0.0, x + 0.05, y, kOccupied);
    p.extent(x - 0.05, y + gap, x + 0.05, height, kOccupied);
    keep.push_back({x, y + gap / 2});
    wall_x.push_back(x);
  }
  for (int placed = 0, tries = 0; placed < boxes && tries < 100000; ++tries) {
    const double cx = uniform(rng, 0.3, width - 0.3), cy = uniform(rng, 0.3, height - 0.3);
    const double sx = uniform(rng, 0.2, 0.6), sy = uniform(rng, 0.2, 0.6), yaw = uniform(rng, -M_PI, M_PI);
    const double radius = std::hypot(sx, sy) / 2;
    bool clear = true;
    for (const auto& [kx, ky] : keep) clear = clear && std::hypot(cx - kx, cy - ky) > radius + 1.0;
    for (const double x : wall_x) clear = clear && std::abs(cx - x) > radius + 0.7;  // ways along the walls stay open
    if (!clear) continue;
    p.box(cx, cy, sx, sy, kOccupied, yaw);
    ++placed;
  }
  return p.grid();
}

}  // namespace

ril_common::OccupancyGrid largeRooms(double resolution) { return staggered(resolution, 20.0, 20.0, 5, 1.2, 40, 19); }

ril_common::OccupancyGrid fineRooms(double resolution) { return staggered(resolution, 10.0, 10.0, 3, 1.0, 15, 7); }

const std::vector<std::string>& names() {
  static const std::vector<std::string> kNames = {"corridor", "narrow_gap", "clutter", "city_blocks", "room_walls",
                                                  "empty", "s_walls", "large_rooms", "fine_rooms"};
  return kNames;
}

double nativeResolution(const std::string& name) {
  if (name == "s_walls" || name == "large_rooms") return 0.05;
  if (name == "fine_rooms") return 0.02;
  return 0.01;
}

ril_common::OccupancyGrid make(const std::string& name, double resolution) {
  if (resolution <= 0) resolution = nativeResolution(name);
  if (name == "corridor") return corridor(resolution);
  if (name == "narrow_gap") return narrowGap(resolution);
  if (name == "clutter") return clutter(resolution);
  if (name == "city_blocks") return cityBlocks(resolution);
  if (name == "room_walls") return roomWalls(resolution);
  if (name == "empty") return empty(resolution);
  if (name == "s_walls") return sWalls(resolution);
  if (name == "large_rooms") return largeRooms(resolution);
  if (name == "fine_rooms") return fineRooms(resolution);
  std::string known;
  for (const std::string& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown test map '" + name + "' (expected one of " + known + ")");
}

}  // namespace test_maps
}  // namespace footstep_planner
