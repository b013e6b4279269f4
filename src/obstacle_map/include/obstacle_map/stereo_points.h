// Dense stereo points for the obstacle model (ROS-free): a disparity image from OpenCV's
// semi-global matcher (StereoSGBM) on a rectified pair, triangulated in the left camera's
// REP-103 optical frame (z forward, x right, y down) and moved into odom with the camera's
// pose. Why SGBM and not stereo_image_proc: the package README ("Stereo matcher").
#pragma once

#include <octomap/Pointcloud.h>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "ril_common/stereo_camera.h"

namespace obstacle_map {

using ril_common::StereoCamera;

struct StereoOptions {
  int num_disparities = 48;   // px searched, [0, n), a multiple of 16: nearest depth fx b / n (0.4 m at 320 px);
                              // the image's first n columns have no match
  int block_size = 7;         // px, odd: SGBM's matching window
  // SGBM's smoothness penalties for a disparity change of 1 px / more between neighbours; light
  // ones keep sub-pixel disparities (OpenCV's usual 8 and 32 block^2 lock them onto whole
  // pixels: 2x the p90 depth error on the city, docs/benchmarks.md); 0: those usual ones.
  int p1 = 8, p2 = 32;
  int uniqueness_ratio = 15;  // %: the best cost must beat the second best by this
  int speckle_window = 100;   // px: disparity blobs smaller than this are removed (0: off)
  int speckle_range = 2;      // px: disparity variation within one blob
  int disp12_max_diff = 1;    // px: left-right consistency check (-1: off)
  // Grey levels per px: the mean |d/dx| of the left image over the block below which a pixel
  // is not matched (SGBM fills textureless areas such as the sky from their borders; as
  // StereoBM's texture threshold).
  double min_texture = 0.5;
  double min_depth = 0.2;     // m along the optical axis: nearer points are dropped
  double max_depth = 8.0;     // m: farther points (disparity below ~2.4 px at 320 px) are dropped
  int stride = 1;             // px: every stride-th pixel of every stride-th row gives a point
};

// Throws std::invalid_argument naming the option at fault.
void validate(const StereoOptions& options);

// A CV_8UC1 image as it is, a CV_8UC3 (RGB) one in grey; std::invalid_argument naming `which`
// image otherwise.
cv::Mat greyImage(const cv::Mat& image, const char* which);

class StereoPoints {
 public:
  explicit StereoPoints(const StereoOptions& options = {});

  // Disparity of the left image in pixels, CV_32F of its size; <= 0 where nothing matched.
  // Images CV_8UC1 (grey) or CV_8UC3 (RGB), of the same size; std::invalid_argument otherwise.
  cv::Mat disparity(const cv::Mat& left, const cv::Mat& right) const;

  // The matched pixels' points (min_depth .. max_depth), in the left optical frame moved by
  // `left_in_odom` (identity: the optical frame itself). std::invalid_argument if the camera is
  // not valid or does not have the disparity's size.
  octomap::Pointcloud points(const cv::Mat& disparity, const StereoCamera& camera,
                             const Eigen::Isometry3d& left_in_odom = Eigen::Isometry3d::Identity()) const;

  const StereoOptions& options() const { return options_; }

 private:
  StereoOptions options_;
  cv::Ptr<cv::StereoSGBM> matcher_;
};

}  // namespace obstacle_map
