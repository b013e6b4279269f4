// A MEMS IMU's measurements (ROS-free): the true angular velocity and specific force of its
// link with white noise and a bias that wanders as a random walk, per axis, sampled at a fixed
// rate: the continuous-time model of Kalibr's "IMU Noise Model" (Furgale et al.), discretised
// at the sample period dt: white noise sigma / sqrt(dt), bias steps sigma_b * sqrt(dt).
#pragma once

#include <Eigen/Core>
#include <random>

namespace ode_humanoid_sim {

// Defaults: Analog Devices ADIS16448 (the IMU of the EuRoC MAV datasets). Its data sheet gives
// the white noise: gyroscope rate noise density 0.0135 deg/s/sqrt(Hz), accelerometer noise
// density 0.23 mg/sqrt(Hz); the bias random walks are not data sheet figures, they are the
// EuRoC calibration of that part (gyroscope 1.9393e-5 rad/s^2/sqrt(Hz), accelerometer
// 3.0e-3 m/s^3/sqrt(Hz)). The turn-on biases are this project's choice (a part calibrated at
// the factory, off by a little at each start).
struct ImuOptions {
  double rate = 200.0;                          // Hz, sim time
  double gyro_noise_density = 2.356e-4;         // rad/s/sqrt(Hz)
  double gyro_bias_random_walk = 1.9393e-5;     // rad/s^2/sqrt(Hz)
  double gyro_turn_on_bias = 1.0e-3;            // rad/s, standard deviation per axis
  double accel_noise_density = 2.256e-3;        // m/s^2/sqrt(Hz)
  double accel_bias_random_walk = 3.0e-3;       // m/s^3/sqrt(Hz)
  double accel_turn_on_bias = 2.0e-2;           // m/s^2, standard deviation per axis
};

// Throws std::invalid_argument naming the option unless rate > 0 and every other figure >= 0.
void checkOptions(const ImuOptions& options);

struct ImuReading {
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();     // rad/s, IMU frame
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();  // m/s^2, specific force (a - g)
};

class ImuModel {
 public:
  // The turn-on biases are drawn from `seed`.
  explicit ImuModel(const ImuOptions& options = {}, unsigned seed = 1);

  // One sample of the true angular velocity (rad/s) and specific force (m/s^2), both in the
  // IMU frame; the biases walk one sample period first.
  ImuReading measure(const Eigen::Vector3d& angular_velocity, const Eigen::Vector3d& specific_force);

  const ImuOptions& options() const { return options_; }
  double period() const { return 1.0 / options_.rate; }  // s
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }
  const Eigen::Vector3d& accelBias() const { return accel_bias_; }
  // Standard deviation of one sample's white noise (rad/s, m/s^2): for the message covariance.
  double gyroSampleSigma() const;
  double accelSampleSigma() const;

 private:
  Eigen::Vector3d gaussian(double sigma);

  ImuOptions options_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d gyro_bias_, accel_bias_;
};

}  // namespace ode_humanoid_sim
