// The simulator's stereo pair as its camera_info describes it (ROS-free): a rectified pinhole
// pair, for the consumers that triangulate its images (anchoring, the obstacle map).
#pragma once

#include <Eigen/Core>

namespace ril_common {

// Both cameras share K; the right one sits `baseline` metres along the left one's x axis
// (camera_info: right P[3] = -fx * baseline).
struct StereoCamera {
  int width = 0, height = 0;  // pixels
  double fx = 0, fy = 0;      // pixels
  double cx = 0, cy = 0;      // pixels (OpenCV: pixel centres at integers)
  double baseline = 0;        // m

  bool valid() const { return width > 0 && height > 0 && fx > 0 && fy > 0 && baseline > 0; }
  // The ray through pixel (u, v), in the left optical frame, with z = 1.
  Eigen::Vector3d ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy}; }
  double disparityAt(double depth) const { return fx * baseline / depth; }
};

}  // namespace ril_common
