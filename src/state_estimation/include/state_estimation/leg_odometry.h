// Kinematic-inertial odometry of a legged robot (ROS-free), after the simplest form of Bloesch
// et al. ("State Estimation for Legged Robots", 2012): the stance sole stands still on the
// ground, so the base is where the legs' forward kinematics put it from that sole; the base's
// tilt (roll, pitch) comes from the IMU's attitude filter, its heading from the stance sole's
// heading through the legs (a gyroscope's bias would turn it; a sole on the ground does not
// turn unless it slips). The stance passes to the other sole when the stance sole lifts off
// and the other carries the robot (in double support it is kept); that sole then stands where
// the legs put it on average over the double support (both soles still on the ground: the
// encoders' noise and counts, a few milliradians a leg, would otherwise pass into the heading at
// every step). Where no tilt is given, the stance sole is taken to stand flat and gives the tilt
// too.
//
// Inputs are what any robot has: the soles in the base frame (forward kinematics of its
// encoders) and their vertical forces (its foot force sensors); the caller computes them, so
// that this knows no robot model.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "state_estimation/rotation.h"

namespace state_estimation {

struct LegOdometryOptions {
  double contact_force = 5.0;  // N, vertical sole force from which a sole carries the robot
};

// Throws std::invalid_argument naming the option unless contact_force >= 0 and finite.
void checkOptions(const LegOdometryOptions& options);

class LegOdometry {
 public:
  explicit LegOdometry(const LegOdometryOptions& options = {});

  // One control step: the soles in the base frame, their vertical forces (N, left, right), and
  // the base's attitude in a z-up frame if an IMU gives it (only its roll and pitch are used).
  // The first step starts the odom frame on the ground under the base (at the left sole's
  // height), x along the base's heading (REP-105), with the left sole standing.
  void update(const Eigen::Isometry3d sole_in_base[2], const double force[2],
              const std::optional<Eigen::Quaterniond>& base_attitude = std::nullopt);
  void reset() { started_ = false; }  // the next update starts anew

  bool started() const { return started_; }
  const Eigen::Isometry3d& baseInOdom() const { return base_in_odom_; }
  int stanceSide() const { return stance_; }  // 0 left, 1 right
  int stanceChanges() const { return changes_; }
  const Eigen::Isometry3d& soleInOdom(int side) const { return sole_in_odom_[side]; }

 private:
  // The base's orientation from the stance sole's heading and the tilt.
  Eigen::Matrix3d orientation(const Eigen::Isometry3d& stance_sole, const Eigen::Isometry3d& stance_in_base,
                              const std::optional<Eigen::Quaterniond>& base_attitude) const;
  void start(const Eigen::Isometry3d sole_in_base[2], const std::optional<Eigen::Quaterniond>& base_attitude);
  // The other sole's flattened pose in odom added to / taken as the mean of the double support's.
  void addLanding(const Eigen::Isometry3d& sole);
  Eigen::Isometry3d landing() const;
  void clearLanding();

  LegOdometryOptions options_;
  bool started_ = false;
  int stance_ = 0;
  int changes_ = 0;
  Eigen::Isometry3d sole_in_odom_[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d base_in_odom_ = Eigen::Isometry3d::Identity();
  // Where the legs put the other sole during this double support: sums of x, y, cos, sin of
  // its heading, and their count.
  double landing_sum_[4] = {0, 0, 0, 0};
  int landing_count_ = 0;
};

// Keeps only the heading of a pose (its x axis projected) and puts it on the ground (z = 0).
Eigen::Isometry3d flattened(const Eigen::Isometry3d& pose);

}  // namespace state_estimation
