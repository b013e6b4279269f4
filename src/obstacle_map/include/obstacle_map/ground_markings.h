// Lines painted on the ground (ROS-free): the city's kerb lines, lighter than the street and
// the pavement (CITY.md), which the OctoMap cannot show (they are flat). A pixel of the left
// image is a marking when it is bright and grey enough and its stereo disparity puts it on
// the ground plane z = 0 (odom); it lands where its ray meets that plane (exact to a few
// millimetres, where the stereo depth is good to centimetres). Every ground pixel is counted
// in the 2-D cell it lands in, the marking ones apart, so that a cell is a marking when enough
// of what was seen of it was.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ril_common/grid_map.h"
#include "obstacle_map/stereo_points.h"

namespace obstacle_map {

struct GroundMarkingOptions {
  double resolution = 0.02;  // m, cell edge
  double max_range = 2.5;    // m from the camera to where the pixel's ray meets the ground
  // HSV (OpenCV's 0-255 scales) of a marking pixel: value at least, saturation at most. In the
  // city's rendering kerb lines are 227 / 7, the pavement at most ~200 / 16, the street ~100.
  int min_value = 210, max_saturation = 30;
  // px: a ground pixel's disparity is within this of the ground plane's at that pixel
  // (facades, obstacles and mismatches are not).
  double disparity_tolerance = 1.0;
  int stride = 1;  // px: every stride-th pixel of every stride-th row
  // A cell is a marking after min_hits marking pixels making at least min_share of its ground
  // pixels (the anti-aliased edge of a line, seen once, is not).
  int min_hits = 2;
  double min_share = 0.4;
};

// Throws std::invalid_argument naming the option at fault.
void validate(const GroundMarkingOptions& options);

struct MarkingStats {
  std::size_t ground_pixels = 0, marking_pixels = 0;
};

class GroundMarkings {
 public:
  explicit GroundMarkings(const GroundMarkingOptions& options = {});

  // The left image (CV_8UC3 RGB) with its disparity (StereoPoints::disparity) and its optical
  // frame in odom. std::invalid_argument if the image, the disparity and the camera disagree.
  MarkingStats insert(const cv::Mat& left_rgb, const cv::Mat& disparity, const ril_common::StereoCamera& camera,
                      const Eigen::Isometry3d& left_in_odom);

  // The cells seen: kOccupied a marking, kFree ground without one, kUnknown not seen; covering
  // every cell seen and a margin (aligned with multiples of the resolution). Nothing seen: a
  // 0 x 0 grid.
  ril_common::OccupancyGrid grid() const;

  const GroundMarkingOptions& options() const { return options_; }
  void clear();

 private:
  struct Counts {
    uint32_t ground = 0, marking = 0;
  };
  // The counts of cell (ix, iy) (the cell of point (ix r, iy r)), the array grown to hold it.
  Counts& at(int ix, int iy);

  GroundMarkingOptions options_;
  // A dense array over the cells seen so far, grown by a margin when a pixel lands outside (a
  // grid of the whole city at 2 cm is a few MB, read in one pass for every frame's grid).
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;  // cells: the array's corner and size
  std::vector<Counts> cells_;
};

}  // namespace obstacle_map
