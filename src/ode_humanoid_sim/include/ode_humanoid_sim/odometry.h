// Kinematic odometry of a legged robot: the stance sole is taken to stand still on flat
// ground, and the base is found from it through the legs' forward kinematics. The stance
// passes to the other sole when the stance sole lifts off (in double support it is kept).
// Each change of stance adds a seeded error to the step, so odometry drifts as a real
// robot's does.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "ode_humanoid_sim/robot_model.h"

namespace ode_humanoid_sim {

struct OdometryOptions {
  double step_scale_sigma = 0.01;  // relative error of each step's length (standard deviation)
  double step_yaw_sigma = 0.002;   // rad, error of each step's heading change (standard deviation)
  double contact_force = 5.0;      // N, vertical force from which a sole counts as standing
  unsigned seed = 1;
};

class KinematicOdometry {
 public:
  // The odom frame starts on the ground under the base, x along the base's heading.
  KinematicOdometry(const RobotModel& model, const std::vector<double>& q0,
                    const OdometryOptions& options = {});

  // Joint positions by model joint index, vertical contact forces of the soles (N).
  void update(const std::vector<double>& q, double left_force, double right_force);

  const Eigen::Isometry3d& baseInOdom() const { return base_in_odom_; }
  int stanceSide() const { return stance_; }  // 0 left, 1 right
  int stanceChanges() const { return changes_; }

 private:
  Eigen::Isometry3d soleInBase(const std::vector<double>& q, int side) const;

  const RobotModel& model_;
  OdometryOptions options_;
  std::mt19937 rng_;
  int sole_link_[2];
  int stance_ = 0;
  int changes_ = 0;
  Eigen::Isometry3d sole_in_odom_[2];
  Eigen::Isometry3d base_in_odom_;
};

// Keeps only the heading of a pose and puts it on the ground plane (z = 0).
Eigen::Isometry3d flattened(const Eigen::Isometry3d& pose);

}  // namespace ode_humanoid_sim
