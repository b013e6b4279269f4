#include "ode_humanoid_sim/imu.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ode_humanoid_sim {

void checkOptions(const ImuOptions& o) {
  if (!(o.rate > 0)) throw std::invalid_argument("imu rate must be > 0 (got " + std::to_string(o.rate) + ")");
  const std::pair<const char*, double> figures[] = {
      {"gyro_noise_density", o.gyro_noise_density},   {"gyro_bias_random_walk", o.gyro_bias_random_walk},
      {"gyro_turn_on_bias", o.gyro_turn_on_bias},     {"accel_noise_density", o.accel_noise_density},
      {"accel_bias_random_walk", o.accel_bias_random_walk}, {"accel_turn_on_bias", o.accel_turn_on_bias}};
  for (const auto& [name, value] : figures)
    if (!(value >= 0)) throw std::invalid_argument(std::string("imu ") + name + " must be >= 0 (got " + std::to_string(value) + ")");
}

ImuModel::ImuModel(const ImuOptions& options, unsigned seed) : options_(options), rng_(seed) {
  checkOptions(options_);
  gyro_bias_ = gaussian(options_.gyro_turn_on_bias);
  accel_bias_ = gaussian(options_.accel_turn_on_bias);
}

Eigen::Vector3d ImuModel::gaussian(double sigma) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = sigma * normal_(rng_);
  return v;
}

double ImuModel::gyroSampleSigma() const { return options_.gyro_noise_density * std::sqrt(options_.rate); }
double ImuModel::accelSampleSigma() const { return options_.accel_noise_density * std::sqrt(options_.rate); }

ImuReading ImuModel::measure(const Eigen::Vector3d& angular_velocity, const Eigen::Vector3d& specific_force) {
  const double root_dt = std::sqrt(period());
  gyro_bias_ += gaussian(options_.gyro_bias_random_walk * root_dt);
  accel_bias_ += gaussian(options_.accel_bias_random_walk * root_dt);
  ImuReading r;
  r.angular_velocity = angular_velocity + gyro_bias_ + gaussian(gyroSampleSigma());
  r.linear_acceleration = specific_force + accel_bias_ + gaussian(accelSampleSigma());
  return r;
}

}  // namespace ode_humanoid_sim
