// Shared by the simulator's tests: the project's humanoid, loaded once, and the test data.
#pragma once

#include <string>

#include "ode_humanoid_sim/robot_model.h"

namespace ode_humanoid_sim {

inline const std::string kData = TEST_DATA_DIR;

inline const RobotModel& humanoid() {
  static const RobotModel model = RobotModel::fromUrdfFile(HUMANOID_URDF);
  return model;
}

}  // namespace ode_humanoid_sim
