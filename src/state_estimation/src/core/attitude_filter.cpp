#include "state_estimation/attitude_filter.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "state_estimation/rotation.h"

namespace state_estimation {

void checkOptions(const AttitudeFilterOptions& o) {
  const auto fail = [](const char* what) { throw std::invalid_argument(std::string("attitude filter: ") + what); };
  if (!(o.kp >= 0)) fail("kp must be >= 0");
  if (!(o.ki >= 0)) fail("ki must be >= 0");
  if (!(o.settle_time >= 0)) fail("settle_time must be >= 0");
  if (!(o.calibration_time >= 0)) fail("calibration_time must be >= 0");
  if (!(o.heading_kp >= 0)) fail("heading_kp must be >= 0");
  if (!(o.heading_ki >= 0)) fail("heading_ki must be >= 0");
  if (!(o.gravity > 0)) fail("gravity must be > 0");
  if (!(o.accept > 0 && o.accept < 1)) fail("accept must be in (0, 1)");
}

AttitudeFilter::AttitudeFilter(const AttitudeFilterOptions& options) : options_(options) { checkOptions(options_); }

Eigen::Quaterniond tiltFromUp(const Eigen::Vector3d& up_in_body) {
  // The body's orientation R maps body to world with R^T e_z = up_in_body: the rotation
  // taking up_in_body onto e_z, the smallest one (no yaw about the body's up).
  return Eigen::Quaterniond::FromTwoVectors(up_in_body.normalized(), Eigen::Vector3d::UnitZ());
}

void AttitudeFilter::update(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt) {
  if (!(dt > 0)) return;
  if (!calibrated_) {
    calibrate(gyro, accel, dt);
    return;
  }
  correct(gyro, accel, dt);
}

void AttitudeFilter::calibrate(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt) {
  if (settle_elapsed_ + 1e-9 < options_.settle_time) {
    settle_elapsed_ += dt;
    orientation_ = tiltFromUp(accel);
    rate_ = gyro;
    return;
  }
  gyro_sum_ += gyro;
  accel_sum_ += accel;
  ++samples_;
  calibration_elapsed_ += dt;
  orientation_ = tiltFromUp(accel_sum_);
  rate_ = gyro - gyro_sum_ / samples_;
  if (calibration_elapsed_ + 1e-9 < options_.calibration_time) return;
  bias_ = gyro_sum_ / samples_;
  calibrated_ = true;
}

void AttitudeFilter::correct(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt) {
  Eigen::Vector3d pull = Eigen::Vector3d::Zero();
  const double f = accel.norm();
  if (std::abs(f / options_.gravity - 1.0) < options_.accept) {
    // The measured up against the estimated up, both in the body frame: their cross product
    // is the rotation (axis and sine of the angle) that would bring the estimate onto it.
    const Eigen::Vector3d estimated_up = orientation_.conjugate() * Eigen::Vector3d::UnitZ();
    pull = (accel / f).cross(estimated_up);
  }
  // The heading error as a turn about the world's vertical, in the body frame.
  Eigen::Vector3d heading_pull = Eigen::Vector3d::Zero();
  if (heading_reference_) {
    const double error = wrapAngle(*heading_reference_ - headingOf(orientation_.toRotationMatrix()));
    heading_pull = error * (orientation_.conjugate() * Eigen::Vector3d::UnitZ());
  }
  bias_ -= (options_.ki * pull + options_.heading_ki * heading_pull) * dt;
  rate_ = gyro - bias_;
  const Eigen::Vector3d omega = rate_ + options_.kp * pull + options_.heading_kp * heading_pull;
  const double angle = omega.norm() * dt;
  if (angle > 0) orientation_ = orientation_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized()));
  orientation_.normalize();
}

}  // namespace state_estimation
