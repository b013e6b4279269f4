#include "obstacle_map/stereo_points.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace obstacle_map {

cv::Mat greyImage(const cv::Mat& image, const char* which) {
  if (image.type() == CV_8UC1) return image;
  if (image.type() == CV_8UC3) {
    cv::Mat out;
    cv::cvtColor(image, out, cv::COLOR_RGB2GRAY);
    return out;
  }
  throw std::invalid_argument(std::string(which) + " image: type " + std::to_string(image.type()) +
                              " (expected CV_8UC1 or CV_8UC3)");
}

void validate(const StereoOptions& o) {
  if (o.num_disparities < 16 || o.num_disparities % 16 != 0)
    throw std::invalid_argument("num_disparities must be a positive multiple of 16");
  if (o.block_size < 1 || o.block_size % 2 == 0) throw std::invalid_argument("block_size must be odd and positive");
  if (o.p1 < 0 || o.p2 < 0 || (o.p2 > 0 && o.p2 <= o.p1)) throw std::invalid_argument("p1, p2 must be >= 0 and p2 > p1");
  if (o.uniqueness_ratio < 0 || o.speckle_window < 0 || o.speckle_range < 0)
    throw std::invalid_argument("uniqueness_ratio, speckle_window and speckle_range must be >= 0");
  if (!(o.min_depth > 0) || !(o.max_depth > o.min_depth))
    throw std::invalid_argument("depths must satisfy 0 < min_depth < max_depth");
  if (!(o.min_texture >= 0)) throw std::invalid_argument("min_texture must be >= 0");
  if (o.stride < 1) throw std::invalid_argument("stride must be >= 1");
}

StereoPoints::StereoPoints(const StereoOptions& options) : options_(options) {
  validate(options_);
  const int area = options_.block_size * options_.block_size;
  const int p1 = options_.p1 > 0 ? options_.p1 : 8 * area;
  const int p2 = options_.p2 > 0 ? options_.p2 : 32 * area;
  matcher_ = cv::StereoSGBM::create(0, options_.num_disparities, options_.block_size, p1, std::max(p2, p1 + 1),
                                    options_.disp12_max_diff, 0, options_.uniqueness_ratio, options_.speckle_window,
                                    options_.speckle_range, cv::StereoSGBM::MODE_SGBM);
}

cv::Mat StereoPoints::disparity(const cv::Mat& left, const cv::Mat& right) const {
  if (left.empty() || left.size() != right.size())
    throw std::invalid_argument("stereo images must be non-empty and of the same size");
  const cv::Mat l = greyImage(left, "left");
  cv::Mat fixed, out;
  matcher_->compute(l, greyImage(right, "right"), fixed);
  fixed.convertTo(out, CV_32F, 1.0 / cv::StereoMatcher::DISP_SCALE);  // SGBM: 1/16 px fixed point
  if (options_.min_texture > 0) {
    cv::Mat gx, texture;
    cv::Sobel(l, gx, CV_32F, 1, 0, 3, 0.25);  // 0.25: a step of 1 per px gives 1
    cv::boxFilter(cv::abs(gx), texture, CV_32F, cv::Size(options_.block_size, options_.block_size));
    out.setTo(-1.0f, texture < options_.min_texture);
  }
  return out;
}

octomap::Pointcloud StereoPoints::points(const cv::Mat& disparity, const ril_common::StereoCamera& cam,
                                         const Eigen::Isometry3d& left_in_odom) const {
  if (!cam.valid()) throw std::invalid_argument("stereo camera: size, focal lengths and baseline must be > 0");
  if (disparity.type() != CV_32F || disparity.cols != cam.width || disparity.rows != cam.height)
    throw std::invalid_argument("disparity must be CV_32F of the camera's size");
  // d = fx b / Z; the depth limits as disparity limits.
  const double fb = cam.fx * cam.baseline;
  const float d_min = static_cast<float>(fb / options_.max_depth), d_max = static_cast<float>(fb / options_.min_depth);
  const Eigen::Matrix3f r = left_in_odom.linear().cast<float>();
  const Eigen::Vector3f t = left_in_odom.translation().cast<float>();
  octomap::Pointcloud cloud;
  cloud.reserve(static_cast<size_t>(cam.width / options_.stride + 1) * (cam.height / options_.stride + 1));
  for (int v = 0; v < cam.height; v += options_.stride) {
    const float* row = disparity.ptr<float>(v);
    for (int u = 0; u < cam.width; u += options_.stride) {
      const float d = row[u];
      if (!(d >= d_min && d <= d_max)) continue;
      const double z = fb / d;
      const Eigen::Vector3f p = r * Eigen::Vector3f(static_cast<float>((u - cam.cx) * z / cam.fx),
                                                    static_cast<float>((v - cam.cy) * z / cam.fy), static_cast<float>(z)) +
                                t;
      cloud.push_back(p.x(), p.y(), p.z());
    }
  }
  return cloud;
}

}  // namespace obstacle_map
