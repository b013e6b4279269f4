#include "ode_humanoid_sim/odometry.h"

#include <cmath>

namespace ode_humanoid_sim {

Eigen::Isometry3d flattened(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  Eigen::Isometry3d flat = Eigen::Isometry3d::Identity();
  flat.linear() = Eigen::AngleAxisd(std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  flat.translation() = Eigen::Vector3d(pose.translation().x(), pose.translation().y(), 0.0);
  return flat;
}

KinematicOdometry::KinematicOdometry(const RobotModel& model, const std::vector<double>& q0,
                                     const OdometryOptions& options)
    : model_(model), options_(options), rng_(options.seed) {
  sole_link_[0] = model.linkIndex("l_sole");
  sole_link_[1] = model.linkIndex("r_sole");
  if (sole_link_[0] < 0 || sole_link_[1] < 0)
    throw ModelError(model.name(), "kinematic odometry needs the REP-120 frames l_sole and r_sole");
  // odom: on the ground under the base (between the soles' plane and the base), base heading.
  const Eigen::Isometry3d left = soleInBase(q0, 0);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = -left.translation().z();
  for (int side = 0; side < 2; ++side) sole_in_odom_[side] = flattened(base * soleInBase(q0, side));
  base_in_odom_ = base;
}

Eigen::Isometry3d KinematicOdometry::soleInBase(const std::vector<double>& q, int side) const {
  const auto poses = model_.forwardKinematics(q);
  return poses[model_.root()].inverse() * poses[sole_link_[side]];
}

void KinematicOdometry::update(const std::vector<double>& q, double left_force, double right_force) {
  const double force[2] = {left_force, right_force};
  const int other = 1 - stance_;
  if (force[stance_] < options_.contact_force && force[other] > options_.contact_force) {
    // The stance sole has lifted and the other one carries the robot: it landed where the
    // legs put it, with this step's error, flat. (In double support the stance is kept.)
    const Eigen::Isometry3d landed = flattened(base_in_odom_ * soleInBase(q, other));
    Eigen::Isometry3d step = sole_in_odom_[stance_].inverse() * landed;
    std::normal_distribution<double> unit(0.0, 1.0);
    step.translation() *= 1.0 + options_.step_scale_sigma * unit(rng_);
    step.linear() = Eigen::AngleAxisd(options_.step_yaw_sigma * unit(rng_), Eigen::Vector3d::UnitZ()) *
                    step.linear();
    // Flattened again: composing rotations through inverse() = transpose() would double any
    // loss of orthonormality at every step.
    sole_in_odom_[other] = flattened(sole_in_odom_[stance_] * step);
    stance_ = other;
    ++changes_;
  }
  base_in_odom_ = sole_in_odom_[stance_] * soleInBase(q, stance_).inverse();
}

}  // namespace ode_humanoid_sim
