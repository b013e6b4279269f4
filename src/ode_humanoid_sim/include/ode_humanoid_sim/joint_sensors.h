// The joint encoders and the foot force-torque sensors as the robot's drivers report them
// (ROS-free): positions quantised to the encoder's counts after a little electrical noise, foot
// wrenches with white noise per axis. Seeded: the same seed, the same readings.
#pragma once

#include <random>
#include <vector>

#include "ode_humanoid_sim/walking_sensors.h"

namespace ode_humanoid_sim {

// Defaults: encoders of ROBOTIS Dynamixel MX-28/MX-64 servos (Darwin-OP's and OP3's): 4096
// counts per revolution (0.088 degrees), reading +-1 count of jitter (sigma half a count). The
// force-torque sensor's noise is this project's choice for a small six-axis strain-gauge sensor
// under a walking foot (several times such a sensor's resolution, for the foot's own vibration):
// 0.5 N per force axis, 0.01 N m per torque axis (the centre of pressure 0.4 mm off under half
// the robot's 51 N).
struct JointSensorOptions {
  int encoder_counts = 4096;         // per revolution of a revolute joint (metre of a prismatic one); 0: exact
  double encoder_noise = 0.5;        // counts, standard deviation before quantisation
  double force_noise = 0.5;          // N, standard deviation per axis
  double torque_noise = 0.01;        // N m, standard deviation per axis about the sole's origin
  double min_cop_force = 1.0;        // N: below this normal force the sensor gives no centre of pressure
};

// Throws std::invalid_argument naming the option unless every figure is >= 0.
void checkOptions(const JointSensorOptions& options);

class JointSensorModel {
 public:
  explicit JointSensorModel(const JointSensorOptions& options = {}, unsigned seed = 1);

  // The encoders' readings of joint positions `q` (rad; m where `prismatic`).
  std::vector<double> encoders(const std::vector<double>& q, const std::vector<bool>& prismatic);
  // The sensor's reading of a foot's true wrench: noisy force, and the centre of pressure of
  // the noisy force and torque (none, zero, under min_cop_force).
  FootWrench footSensor(const FootWrench& truth);

  const JointSensorOptions& options() const { return options_; }

 private:
  double gaussian(double sigma) { return sigma * normal_(rng_); }

  JointSensorOptions options_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace ode_humanoid_sim
