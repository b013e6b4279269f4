#include "footstep_planner/ground_markings.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace footstep_planner {

void validate(const GroundMarkingOptions& o) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("ground markings: " + what);
  };
  require(o.resolution > 0, "resolution must be > 0");
  require(o.max_range > 0, "max_range must be > 0");
  require(o.min_value >= 0 && o.min_value <= 255, "min_value must be in 0..255");
  require(o.max_saturation >= 0 && o.max_saturation <= 255, "max_saturation must be in 0..255");
  require(o.disparity_tolerance > 0, "disparity_tolerance must be > 0");
  require(o.stride >= 1, "stride must be >= 1");
  require(o.min_hits >= 1, "min_hits must be >= 1");
  require(o.min_share > 0 && o.min_share <= 1, "min_share must be in (0, 1]");
}

GroundMarkings::GroundMarkings(const GroundMarkingOptions& options) : options_(options) { validate(options_); }

MarkingStats GroundMarkings::insert(const cv::Mat& left_rgb, const cv::Mat& disparity, const StereoCamera& camera,
                                    const Eigen::Isometry3d& left_in_odom) {
  if (left_rgb.type() != CV_8UC3 || disparity.type() != CV_32F || left_rgb.size() != disparity.size())
    throw std::invalid_argument("ground markings: an RGB image and a CV_32F disparity of its size expected");
  if (!camera.valid() || camera.width != left_rgb.cols || camera.height != left_rgb.rows)
    throw std::invalid_argument("ground markings: the camera does not describe the image");
  cv::Mat hsv;
  cv::cvtColor(left_rgb, hsv, cv::COLOR_RGB2HSV);
  const Eigen::Matrix3d R = left_in_odom.linear();
  const Eigen::Vector3d eye = left_in_odom.translation();
  const double fb = camera.fx * camera.baseline, r = options_.resolution;
  MarkingStats stats;
  if (!(eye.z() > 0)) return stats;  // a camera at or below the ground sees none of it
  for (int v = 0; v < hsv.rows; v += options_.stride)
    for (int u = 0; u < hsv.cols; u += options_.stride) {
      const float d = disparity.at<float>(v, u);
      if (!(d > 0)) continue;
      // The pixel's ray (optical z = 1) in odom and where it meets z = 0: depth t along the axis.
      const Eigen::Vector3d ray = R * Eigen::Vector3d((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
      if (!(ray.z() < 0)) continue;
      const double t = -eye.z() / ray.z();
      if (std::abs(d - fb / t) > options_.disparity_tolerance || t * ray.norm() > options_.max_range) continue;
      const Eigen::Vector3d p = eye + t * ray;
      Counts& c = cells_[key(static_cast<int>(std::floor(p.x() / r)), static_cast<int>(std::floor(p.y() / r)))];
      ++c.ground;
      ++stats.ground_pixels;
      const cv::Vec3b& px = hsv.at<cv::Vec3b>(v, u);
      if (px[2] >= options_.min_value && px[1] <= options_.max_saturation) {
        ++c.marking;
        ++stats.marking_pixels;
      }
    }
  return stats;
}

OccupancyGrid GroundMarkings::grid() const {
  if (cells_.empty()) return {};
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = std::numeric_limits<int>::min(), y1 = x1;
  const auto cellOf = [](uint64_t k) { return std::make_pair(int32_t(uint32_t(k >> 32)), int32_t(uint32_t(k))); };
  for (const auto& [k, c] : cells_) {
    const auto [ix, iy] = cellOf(k);
    x0 = std::min(x0, ix), x1 = std::max(x1, ix), y0 = std::min(y0, iy), y1 = std::max(y1, iy);
  }
  const double r = options_.resolution;
  OccupancyGrid g(x1 - x0 + 1, y1 - y0 + 1, r, x0 * r, y0 * r, OccupancyGrid::kUnknown);
  for (const auto& [k, c] : cells_) {
    const auto [ix, iy] = cellOf(k);
    const bool marking = c.marking >= uint32_t(options_.min_hits) && c.marking >= options_.min_share * c.ground;
    g.at(ix - x0, iy - y0) = marking ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
  }
  return g;
}

}  // namespace footstep_planner
