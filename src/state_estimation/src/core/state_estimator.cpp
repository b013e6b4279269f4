#include "state_estimation/state_estimator.h"

namespace state_estimation {

void checkOptions(const StateEstimatorOptions& o) {
  checkOptions(o.legs);
  checkOptions(o.attitude);
}

StateEstimator::StateEstimator(const StateEstimatorOptions& options)
    : attitude_(options.attitude), legs_(options.legs) {}

void StateEstimator::addImu(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt) {
  attitude_.update(gyro, accel, dt);
}

void StateEstimator::addLegs(const Eigen::Isometry3d sole_in_base[2], const double force[2],
                             const std::optional<Eigen::Isometry3d>& imu_in_base) {
  if (!imu_in_base || !attitude_.calibrated()) {
    legs_.update(sole_in_base, force);
    base_in_odom_ = legs_.baseInOdom();
    legs_previous_ = base_in_odom_.translation();
    ready_ = !imu_in_base;
    return;
  }
  const Eigen::Matrix3d base_in_imu = imu_in_base->linear().transpose();
  if (!ready_) {
    // The calibration is over, the robot stands flat-footed: the filter starts from the legs'
    // attitude (its yaw frame becomes odom, its tilt the soles' and not the mean specific
    // force's, which its turn-on bias tilts: no jump for the controller), the gravity pulling
    // the tilt on from there.
    attitude_.setOrientation(Eigen::Quaterniond(legs_.baseInOdom().linear() * imu_in_base->linear()));
    ready_ = true;
  }
  const Eigen::Quaterniond tilt(attitude_.orientation() * base_in_imu);  // the base's, heading unused
  legs_.update(sole_in_base, force, tilt);
  const Eigen::Isometry3d& legs = legs_.baseInOdom();
  attitude_.setHeadingReference(headingOf(legs.linear() * imu_in_base->linear()));
  const Eigen::Matrix3d orientation = attitude_.orientation() * base_in_imu;
  const double legs_off = wrapAngle(headingOf(orientation) - headingOf(legs.linear()));
  const Eigen::Vector3d moved = legs.translation() - legs_previous_;
  base_in_odom_.translation().head<2>() += Eigen::Rotation2Dd(legs_off) * moved.head<2>();
  base_in_odom_.translation().z() = legs.translation().z();
  base_in_odom_.linear() = orientation;
  legs_previous_ = legs.translation();
}

}  // namespace state_estimation
