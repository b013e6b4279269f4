// The robot's base state from its own sensors (ROS-free): the IMU's attitude filter and the
// legs' kinematic odometry, fused.
//
// - Tilt (roll, pitch): the attitude filter's (gravity against the integrated gyroscope).
// - Heading: the integrated gyroscope's, smooth and free of the legs' per-step jitter (each
//   landing sole is placed through encoders that count and jitter: a few milliradians a
//   step), pulled slowly towards the legs' heading, which learns it the gyroscope's yaw bias
//   (the legs' heading does not drift with time, only with steps).
// - Position: the legs' odometry (Bloesch et al. 2012, LegOdometry) step by step, its
//   displacements turned by what the fused heading says the legs' heading is off.
// Before the attitude filter has calibrated (the robot standing, its first
// standingTime() s) the estimate is the legs' alone and ready() is false: a robot should not
// walk off before it knows its gyroscope's bias.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "state_estimation/attitude_filter.h"
#include "state_estimation/leg_odometry.h"

namespace state_estimation {

struct StateEstimatorOptions {
  LegOdometryOptions legs;
  AttitudeFilterOptions attitude;  // its heading_kp, heading_ki: the legs' pull on the heading
};

// Throws std::invalid_argument naming the option (see the options' own checks).
void checkOptions(const StateEstimatorOptions& options);

class StateEstimator {
 public:
  explicit StateEstimator(const StateEstimatorOptions& options = {});

  // One IMU sample: angular velocity (rad/s) and specific force (m/s^2) in the IMU's frame,
  // `dt` s after the previous one.
  void addImu(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt);
  // One control step: the soles in the base frame (the encoders' forward kinematics), their
  // vertical forces (N, left, right; the foot force sensors), and the IMU in the base frame
  // (none: a robot without an IMU, the legs' odometry alone, its tilt the stance sole's).
  void addLegs(const Eigen::Isometry3d sole_in_base[2], const double force[2],
               const std::optional<Eigen::Isometry3d>& imu_in_base);

  // The estimate is the fused one (the attitude filter has calibrated), or the legs' alone for
  // a robot without an IMU.
  bool ready() const { return ready_; }
  // The base in odom (REP-105): the frame starts on the ground under the base at the first
  // addLegs(), x along its heading.
  const Eigen::Isometry3d& baseInOdom() const { return base_in_odom_; }
  const LegOdometry& legs() const { return legs_; }
  const AttitudeFilter& attitude() const { return attitude_; }

 private:
  AttitudeFilter attitude_;
  LegOdometry legs_;
  bool ready_ = false;
  Eigen::Isometry3d base_in_odom_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d legs_previous_ = Eigen::Vector3d::Zero();  // the legs' base position at the last step
};

}  // namespace state_estimation
