// The torso's attitude from a raw IMU (ROS-free): a complementary filter after Mahony et al.
// ("Nonlinear complementary filters on the special orthogonal group", 2008): the gyroscope's
// rates integrated, pulled towards the gravity the accelerometer feels, with the gyroscope's
// bias estimated by the integral of that pull. Roll and pitch are observed; yaw is
// integrated, its drift the gyroscope's bias left over, which the first seconds of standing
// still measure (the robot stands when it starts), unless a heading reference is given: then
// it pulls the heading as gravity pulls the tilt, slowly, and its integral learns the yaw
// bias (as Mahony's magnetometer does; here the legs' heading, StateEstimator).
#pragma once

#include <Eigen/Geometry>
#include <optional>

namespace state_estimation {

struct AttitudeFilterOptions {
  double kp = 0.3;                // 1/s: how fast the gravity direction corrects roll and pitch
                                  // (slow: a walk's own accelerations tilt what it feels)
  double ki = 0.005;              // 1/s^2: how fast that correction learns the gyroscope's bias
  double gravity = 9.81;          // m/s^2
  double accept = 0.15;           // the accelerometer is trusted while |f| is within (1 +- accept) g
  double settle_time = 1.5;       // s at the start before the calibration: the robot stands up
                                  // and settles (a net turn then would pass into the bias)
  double calibration_time = 5.0;  // s of standing still after that: the gyroscope's bias is
                                  // its mean rate, the attitude the mean specific force's tilt
  // A heading reference's pull: critically damped at sqrt(heading_ki) = 0.0025 rad/s, so that
  // the gyroscope rules for minutes (the legs' heading errs by a little at every step, the
  // same way while the gait is the same) and the legs only over a long walk, against the
  // gyroscope's wandering bias (odometry_bench: docs/benchmarks.md).
  double heading_kp = 0.005;      // 1/s: how fast a heading reference corrects the heading
  double heading_ki = 6.25e-6;    // 1/s^2: how fast that correction learns the yaw bias

  // s the robot must stand still at the start: settle_time + calibration_time.
  double standingTime() const { return settle_time + calibration_time; }
};

// Throws std::invalid_argument naming the option unless kp, ki, settle_time, calibration_time,
// heading_kp, heading_ki >= 0, gravity > 0 and accept in (0, 1).
void checkOptions(const AttitudeFilterOptions& options);

class AttitudeFilter {
 public:
  explicit AttitudeFilter(const AttitudeFilterOptions& options = {});

  // One IMU sample: angular velocity (rad/s) and specific force (m/s^2, gravity included) in
  // the IMU's frame, `dt` s after the previous one.
  void update(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt);
  // The IMU's orientation is `orientation` now (as another sensor knows it): the filter's yaw
  // frame becomes that sensor's, its tilt goes on from there.
  void setOrientation(const Eigen::Quaterniond& orientation) { orientation_ = orientation.normalized(); }
  // The IMU's heading as measured otherwise (rad, in the filter's yaw frame), from now until
  // the next one: it pulls the heading in every update.
  void setHeadingReference(double heading) { heading_reference_ = heading; }

  bool calibrated() const { return calibrated_; }
  // The IMU's frame in a frame with z up and x along the IMU's heading when it started.
  const Eigen::Quaterniond& orientation() const { return orientation_; }
  const Eigen::Vector3d& gyroBias() const { return bias_; }
  // The latest rate with the bias taken off (rad/s, IMU frame).
  const Eigen::Vector3d& angularVelocity() const { return rate_; }

 private:
  void calibrate(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt);
  void correct(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt);

  AttitudeFilterOptions options_;
  bool calibrated_ = false;
  double settle_elapsed_ = 0, calibration_elapsed_ = 0;  // s
  Eigen::Vector3d gyro_sum_ = Eigen::Vector3d::Zero(), accel_sum_ = Eigen::Vector3d::Zero();
  int samples_ = 0;
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_ = Eigen::Vector3d::Zero();
  std::optional<double> heading_reference_;  // rad
};

// The rotation that tilts z onto `up` (a unit vector in the body frame seen from the world:
// the body's roll and pitch), with no yaw.
Eigen::Quaterniond tiltFromUp(const Eigen::Vector3d& up_in_body);

}  // namespace state_estimation
