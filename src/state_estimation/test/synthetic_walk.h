// Synthetic walks whose truth is known, for the estimators' tests: the soles set down on the
// ground and the base moving (and tilting) between them, the soles seen from the base as
// forward kinematics would give them, the forces as the support phases load the feet.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "state_estimation/leg_odometry.h"

namespace state_estimation {

inline Eigen::Isometry3d pose(double x, double y, double z, double yaw, double roll = 0, double pitch = 0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

inline Eigen::Quaterniond attitudeOf(const Eigen::Isometry3d& base) { return Eigen::Quaterniond(base.linear()); }

// A walk in the world: each step lifts one sole and sets it down 0.06 m further along an arc
// turning `turn` rad per step; the base sways, tilts and stays between the soles.
struct Walk {
  double turn = 0.0;
  double tilt = 0.0;  // rad, amplitude of the base's roll and pitch
  bool with_imu = true;
  // Forward kinematics' noise per sample and leg (the encoders'): the sole's heading (rad) and
  // position (m) seen from the base, 1 sigma; drawn from `seed`.
  double fk_heading_noise = 0.0, fk_position_noise = 0.0;
  unsigned seed = 1;

  struct Sample {
    Eigen::Isometry3d base, sole[2];
    double force[2];
  };

  std::vector<Sample> samples(int steps) const {
    std::vector<Sample> out;
    Eigen::Isometry3d sole[2] = {pose(0, 0.05, 0, 0), pose(0, -0.05, 0, 0)};
    double heading = 0;
    for (int i = 0; i < steps; ++i) {
      const int swing = i % 2 == 0 ? 1 : 0;  // the right foot first
      heading += turn;
      const Eigen::Isometry3d& stance = sole[1 - swing];
      const Eigen::Isometry3d target = stance * pose(0.06, swing == 0 ? 0.1 : -0.1, 0, turn);
      const Eigen::Isometry3d from = sole[swing];
      for (int k = 0; k <= 40; ++k) {  // double support (k < 10), swing, double support (k > 30)
        const double s = std::clamp((k - 10) / 20.0, 0.0, 1.0);
        Sample sm;
        sm.sole[1 - swing] = stance;
        const Eigen::Vector3d p = (1 - s) * from.translation() + s * target.translation();
        const double yaw = std::atan2(from.linear()(1, 0), from.linear()(0, 0)) +
                           s * std::remainder(std::atan2(target.linear()(1, 0), target.linear()(0, 0)) -
                                                  std::atan2(from.linear()(1, 0), from.linear()(0, 0)), 2 * M_PI);
        sm.sole[swing] = pose(p.x(), p.y(), 0.03 * std::sin(M_PI * s), yaw);
        const Eigen::Vector3d mid = 0.5 * (sm.sole[0].translation() + sm.sole[1].translation());
        const double phase = i + k / 40.0;
        sm.base = pose(mid.x(), mid.y(), 0.22, heading - turn / 2, tilt * std::sin(phase * M_PI), tilt * std::cos(phase));
        sm.force[swing] = (k < 10 || k > 30) ? 100.0 : 0.0;
        sm.force[1 - swing] = 200.0 - sm.force[swing];
        out.push_back(sm);
      }
      sole[swing] = target;
    }
    return out;
  }

  // Runs the odometry over the walk; returns the largest error of its base against the truth
  // seen from where it started (m, rad of rotation).
  std::pair<double, double> error(int steps, LegOdometry* odom, double* final_heading_error = nullptr) const {
    const std::vector<Sample> walk = samples(steps);
    Eigen::Isometry3d odom_from_world = Eigen::Isometry3d::Identity();
    double pos = 0, rot = 0;
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (size_t n = 0; n < walk.size(); ++n) {
      const Sample& sm = walk[n];
      Eigen::Isometry3d in_base[2] = {sm.base.inverse() * sm.sole[0], sm.base.inverse() * sm.sole[1]};
      for (Eigen::Isometry3d& leg : in_base)
        leg = pose(fk_position_noise * normal(rng), fk_position_noise * normal(rng), 0, fk_heading_noise * normal(rng)) * leg;
      odom->update(in_base, sm.force, with_imu ? std::optional<Eigen::Quaterniond>(attitudeOf(sm.base)) : std::nullopt);
      if (n == 0) odom_from_world = odom->baseInOdom() * sm.base.inverse();
      const Eigen::Isometry3d truth = odom_from_world * sm.base;
      pos = std::max(pos, (odom->baseInOdom().translation() - truth.translation()).norm());
      rot = std::max(rot, Eigen::AngleAxisd(odom->baseInOdom().linear().transpose() * truth.linear()).angle());
      if (final_heading_error)
        *final_heading_error = std::remainder(headingOf(odom->baseInOdom().linear()) - headingOf(truth.linear()), 2 * M_PI);
    }
    return {pos, rot};
  }
};

}  // namespace state_estimation
