#include "footstep_planner/test_maps.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace footstep_planner {
namespace test_maps {
namespace {

constexpr double kSide = 4.0;  // m, every map's width and height

// Paints boxes (m, in the map's frame) into an image whose row iy and column ix are the grid's
// cells, with cv::fillConvexPoly (sub-cell corners: 4 fractional bits).
class Painter {
 public:
  Painter(double resolution, double ox, double oy, int8_t fill)
      : res_(resolution), ox_(ox), oy_(oy),
        img_(int(std::lround(kSide / resolution)), int(std::lround(kSide / resolution)), CV_8SC1,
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
    extent(ox_, oy_, ox_ + kSide, oy_ + thickness, ril_common::OccupancyGrid::kOccupied);
    extent(ox_, oy_ + kSide - thickness, ox_ + kSide, oy_ + kSide, ril_common::OccupancyGrid::kOccupied);
    extent(ox_, oy_, ox_ + thickness, oy_ + kSide, ril_common::OccupancyGrid::kOccupied);
    extent(ox_ + kSide - thickness, oy_, ox_ + kSide, oy_ + kSide, ril_common::OccupancyGrid::kOccupied);
  }

  ril_common::OccupancyGrid grid() const {
    ril_common::OccupancyGrid g(img_.cols, img_.rows, res_, ox_, oy_);
    for (int iy = 0; iy < img_.rows; ++iy)
      for (int ix = 0; ix < img_.cols; ++ix) g.at(ix, iy) = img_.at<int8_t>(iy, ix);
    return g;
  }

 private:
  double res_, ox_, oy_;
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

const std::vector<std::string>& names() {
  static const std::vector<std::string> kNames = {"corridor", "narrow_gap", "clutter", "city_blocks"};
  return kNames;
}

ril_common::OccupancyGrid make(const std::string& name, double resolution) {
  if (name == "corridor") return corridor(resolution);
  if (name == "narrow_gap") return narrowGap(resolution);
  if (name == "clutter") return clutter(resolution);
  if (name == "city_blocks") return cityBlocks(resolution);
  std::string known;
  for (const std::string& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown test map '" + name + "' (expected one of " + known + ")");
}

}  // namespace test_maps
}  // namespace footstep_planner
