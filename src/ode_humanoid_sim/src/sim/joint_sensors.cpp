#include "ode_humanoid_sim/joint_sensors.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ode_humanoid_sim {

void checkOptions(const JointSensorOptions& o) {
  if (o.encoder_counts < 0) throw std::invalid_argument("encoder_counts must be >= 0 (got " + std::to_string(o.encoder_counts) + ")");
  const std::pair<const char*, double> figures[] = {{"encoder_noise", o.encoder_noise},
                                                    {"force_noise", o.force_noise},
                                                    {"torque_noise", o.torque_noise},
                                                    {"min_cop_force", o.min_cop_force}};
  for (const auto& [name, value] : figures)
    if (!(value >= 0 && std::isfinite(value)))
      throw std::invalid_argument(std::string(name) + " must be >= 0 and finite (got " + std::to_string(value) + ")");
}

JointSensorModel::JointSensorModel(const JointSensorOptions& options, unsigned seed) : options_(options), rng_(seed) {
  checkOptions(options_);
}

std::vector<double> JointSensorModel::encoders(const std::vector<double>& q, const std::vector<bool>& prismatic) {
  std::vector<double> out(q);
  if (options_.encoder_counts == 0) return out;
  for (size_t j = 0; j < out.size(); ++j) {
    const double count = (j < prismatic.size() && prismatic[j] ? 1.0 : 2 * M_PI) / options_.encoder_counts;
    out[j] = std::round((q[j] + gaussian(options_.encoder_noise * count)) / count) * count;
  }
  return out;
}

FootWrench JointSensorModel::footSensor(const FootWrench& truth) {
  FootWrench w;
  for (int i = 0; i < 3; ++i) w.force[i] = truth.force[i] + gaussian(options_.force_noise);
  // The true torque about the sole's origin from the true centre of pressure (the ground's
  // wrench has no moment about it in the sole plane): tau_x = y Fz, tau_y = -x Fz.
  const double tau_x = truth.cop.y() * truth.force.z() + gaussian(options_.torque_noise);
  const double tau_y = -truth.cop.x() * truth.force.z() + gaussian(options_.torque_noise);
  if (w.force.z() >= options_.min_cop_force) w.cop = Eigen::Vector2d(-tau_y / w.force.z(), tau_x / w.force.z());
  return w;
}

}  // namespace ode_humanoid_sim
