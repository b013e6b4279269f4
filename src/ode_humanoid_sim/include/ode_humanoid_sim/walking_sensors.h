// What the walking controller senses at one control step: the robot's own sensors and its
// state estimate, never the simulator's truth. The simulator's sensor models fill it here; on
// a robot its drivers and state estimator would.
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace ode_humanoid_sim {

// A foot's 6-axis force-torque sensor, reduced to what balance control uses.
struct FootWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, the ground's force on the foot, sole frame
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();    // m, its centre of pressure on the sole plane, sole frame
};

struct WalkingSensors {
  double t = 0.0;          // s
  std::vector<double> q;   // joint positions by model joint index (rad, m): the encoders
  Eigen::Isometry3d base_in_odom = Eigen::Isometry3d::Identity();  // the torso's pose estimate (REP-105 odom)
  bool base_ready = true;  // false: the estimator is still calibrating (the robot must stand)
  FootWrench foot[2];      // left, right
};

}  // namespace ode_humanoid_sim
