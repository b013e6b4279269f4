#include "state_estimation/leg_odometry.h"

#include <cmath>
#include <stdexcept>

namespace state_estimation {

void checkOptions(const LegOdometryOptions& o) {
  if (!(o.contact_force >= 0) || !std::isfinite(o.contact_force))
    throw std::invalid_argument("leg odometry options: contact_force must be >= 0 (N)");
}

Eigen::Isometry3d flattened(const Eigen::Isometry3d& pose) {
  Eigen::Isometry3d flat = Eigen::Isometry3d::Identity();
  flat.linear() = Eigen::AngleAxisd(headingOf(pose.linear()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  flat.translation() = Eigen::Vector3d(pose.translation().x(), pose.translation().y(), 0.0);
  return flat;
}

LegOdometry::LegOdometry(const LegOdometryOptions& options) : options_(options) { checkOptions(options_); }

Eigen::Matrix3d LegOdometry::orientation(const Eigen::Isometry3d& stance_sole, const Eigen::Isometry3d& stance_in_base,
                                         const std::optional<Eigen::Quaterniond>& base_attitude) const {
  const Eigen::Matrix3d flat_sole = stance_sole.linear() * stance_in_base.linear().transpose();
  if (!base_attitude) return flat_sole;
  // The IMU's tilt, turned to the heading the stance sole gives.
  const Eigen::Matrix3d tilt = base_attitude->normalized().toRotationMatrix();
  return Eigen::AngleAxisd(headingOf(flat_sole) - headingOf(tilt), Eigen::Vector3d::UnitZ()) * tilt;
}

void LegOdometry::start(const Eigen::Isometry3d sole_in_base[2], const std::optional<Eigen::Quaterniond>& base_attitude) {
  // Heading 0, the tilt as sensed (or as the left sole standing flat gives it).
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = orientation(Eigen::Isometry3d::Identity(), sole_in_base[0], base_attitude);
  base.linear() = Eigen::AngleAxisd(-headingOf(base.linear()), Eigen::Vector3d::UnitZ()) * base.linear();
  base.translation().z() = -(base.linear() * sole_in_base[0].translation()).z();
  for (int side = 0; side < 2; ++side) sole_in_odom_[side] = flattened(base * sole_in_base[side]);
  base_in_odom_ = base;
  stance_ = 0;
  changes_ = 0;
  clearLanding();
  started_ = true;
}

void LegOdometry::clearLanding() {
  for (double& v : landing_sum_) v = 0;
  landing_count_ = 0;
}

void LegOdometry::addLanding(const Eigen::Isometry3d& sole) {
  const Eigen::Isometry3d flat = flattened(sole);
  const double heading = headingOf(flat.linear());
  const double values[4] = {flat.translation().x(), flat.translation().y(), std::cos(heading), std::sin(heading)};
  for (int i = 0; i < 4; ++i) landing_sum_[i] += values[i];
  ++landing_count_;
}

Eigen::Isometry3d LegOdometry::landing() const {
  Eigen::Isometry3d mean = Eigen::Isometry3d::Identity();
  mean.linear() = Eigen::AngleAxisd(std::atan2(landing_sum_[3], landing_sum_[2]), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  mean.translation() = Eigen::Vector3d(landing_sum_[0] / landing_count_, landing_sum_[1] / landing_count_, 0.0);
  return mean;
}

void LegOdometry::update(const Eigen::Isometry3d sole_in_base[2], const double force[2],
                         const std::optional<Eigen::Quaterniond>& base_attitude) {
  if (!started_) start(sole_in_base, base_attitude);
  const auto placeBase = [&] {
    const Eigen::Isometry3d& stance_sole = sole_in_odom_[stance_];
    const Eigen::Isometry3d& stance_in_base = sole_in_base[stance_];
    base_in_odom_.linear() = orientation(stance_sole, stance_in_base, base_attitude);
    base_in_odom_.translation() = stance_sole.translation() - base_in_odom_.linear() * stance_in_base.translation();
  };
  placeBase();
  const int other = 1 - stance_;
  const bool stance_carries = force[stance_] >= options_.contact_force, other_carries = force[other] > options_.contact_force;
  if (!other_carries) {
    clearLanding();  // in the air: a new landing to come
  } else if (stance_carries) {
    addLanding(base_in_odom_ * sole_in_base[other]);
  }
  if (!stance_carries && other_carries) {
    // The stance sole has lifted and the other one carries the robot: it stands where the
    // legs put it during the double support (or now, if there was none), flat on the ground.
    if (landing_count_ == 0) addLanding(base_in_odom_ * sole_in_base[other]);
    sole_in_odom_[other] = landing();
    clearLanding();
    stance_ = other;
    ++changes_;
    placeBase();
  }
}

}  // namespace state_estimation
