// Headings of rotations in a z-up frame (ROS-free).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace state_estimation {

// The heading (rad) of a rotation's x axis projected on the ground plane.
inline double headingOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }
// An angle in [-pi, pi].
inline double wrapAngle(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace state_estimation
