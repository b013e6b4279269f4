#include "obstacle_map/ground_markings.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace obstacle_map {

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

void GroundMarkings::clear() {
  cells_.clear();
  width_ = height_ = 0;
}

GroundMarkings::Counts& GroundMarkings::at(int ix, int iy) {
  if (ix < x0_ || iy < y0_ || ix >= x0_ + width_ || iy >= y0_ + height_) {
    constexpr int kMargin = 64;  // cells
    const bool empty = width_ == 0;
    const int x0 = empty ? ix - kMargin : std::min(x0_, ix - kMargin);
    const int y0 = empty ? iy - kMargin : std::min(y0_, iy - kMargin);
    const int x1 = empty ? ix + kMargin : std::max(x0_ + width_ - 1, ix + kMargin);
    const int y1 = empty ? iy + kMargin : std::max(y0_ + height_ - 1, iy + kMargin);
    const int w = x1 - x0 + 1;
    std::vector<Counts> grown(size_t(w) * (y1 - y0 + 1));
    for (int y = 0; y < height_; ++y)
      std::copy_n(cells_.begin() + size_t(y) * width_, width_, grown.begin() + size_t(y0_ + y - y0) * w + (x0_ - x0));
    cells_.swap(grown);
    x0_ = x0, y0_ = y0, width_ = w, height_ = y1 - y0 + 1;
  }
  return cells_[size_t(iy - y0_) * width_ + (ix - x0_)];
}

MarkingStats GroundMarkings::insert(const cv::Mat& left_rgb, const cv::Mat& disparity, const ril_common::StereoCamera& camera,
                                    const Eigen::Isometry3d& left_in_odom) {
  if (left_rgb.type() != CV_8UC3 || disparity.type() != CV_32F || left_rgb.size() != disparity.size())
    throw std::invalid_argument("ground markings: an RGB image and a CV_32F disparity of its size expected");
  if (!camera.valid() || camera.width != left_rgb.cols || camera.height != left_rgb.rows)
    throw std::invalid_argument("ground markings: the camera does not describe the image");
  cv::Mat hsv;
  cv::cvtColor(left_rgb, hsv, cv::COLOR_RGB2HSV);
  const Eigen::Matrix3d R = left_in_odom.linear();
  const Eigen::Vector3d eye = left_in_odom.translation();
  const double r = options_.resolution;
  MarkingStats stats;
  if (!(eye.z() > 0)) return stats;  // a camera at or below the ground sees none of it
  for (int v = 0; v < hsv.rows; v += options_.stride)
    for (int u = 0; u < hsv.cols; u += options_.stride) {
      const float d = disparity.at<float>(v, u);
      if (!(d > 0)) continue;
      // The pixel's ray (optical z = 1) in odom and where it meets z = 0: depth t along the axis.
      const Eigen::Vector3d ray = R * camera.ray(u, v);
      if (!(ray.z() < 0)) continue;
      const double t = -eye.z() / ray.z();
      if (std::abs(d - camera.disparityAt(t)) > options_.disparity_tolerance || t * ray.norm() > options_.max_range) continue;
      const Eigen::Vector3d p = eye + t * ray;
      Counts& c = at(static_cast<int>(std::floor(p.x() / r)), static_cast<int>(std::floor(p.y() / r)));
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

ril_common::OccupancyGrid GroundMarkings::grid() const {
  const double r = options_.resolution;
  ril_common::OccupancyGrid g(width_, height_, r, x0_ * r, y0_ * r, ril_common::OccupancyGrid::kUnknown);
  for (size_t i = 0; i < cells_.size(); ++i) {
    const Counts& c = cells_[i];
    if (c.ground == 0) continue;
    const bool marking = c.marking >= uint32_t(options_.min_hits) && c.marking >= options_.min_share * c.ground;
    g.cells[i] = marking ? ril_common::OccupancyGrid::kOccupied : ril_common::OccupancyGrid::kFree;
  }
  return g;
}

}  // namespace obstacle_map
