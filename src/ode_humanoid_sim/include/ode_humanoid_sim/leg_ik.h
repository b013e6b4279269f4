// Analytic inverse kinematics of the humanoid's 6-DOF legs (ROS-free).
//
// The legs are those of urdf/make_humanoid.py: hip yaw (z), roll (x), pitch (y) intersecting at
// the hip point; a knee pitch (y) a thigh length below; ankle pitch (y) and roll (x) intersecting
// at the ankle, a shin length below the knee; the sole frame straight below the ankle. All
// joint frames are parallel to the base at zero angles (the straight leg). The closed form is
// the one of Kajita et al., "Introduction to Humanoid Robotics" (2014), section 2.5.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "ode_humanoid_sim/robot_model.h"

namespace ode_humanoid_sim {

// How a solve went, in the manner of OMPL's planner status: a value, not an exception.
enum class IkStatus {
  kExact,         // the joint angles put the sole exactly where asked, within the joint limits
  kJointLimits,   // an exact solution exists, but it breaks a joint limit (angles unclamped)
  kOutOfReach,    // the ankle is too far from (or too near) the hip: the angles returned are
                  // those of the nearest pose (the leg stretched or folded towards it)
};

const char* toString(IkStatus status);

// Leg joint order of every array here: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll.
using LegAngles = std::array<double, 6>;

struct LegIkResult {
  IkStatus status = IkStatus::kExact;
  LegAngles q{};
  // kJointLimits: the first joint out of its limits (0..5) and by how much (rad); else -1, 0.
  int limit_joint = -1;
  double limit_excess = 0.0;
};

// One leg's geometry and joints, read from a RobotModel.
class LegKinematics {
 public:
  // side 0: left (joints l_...), 1: right (r_...). Throws ModelError if the model's leg is not
  // of the form above (joint names, axes, coincident hip and ankle axes, sole below the ankle).
  LegKinematics(const RobotModel& model, int side);

  // Joint angles that put the sole link at `sole` when the base link is at `base` (both poses
  // in one frame, e.g. odom).
  LegIkResult solve(const Eigen::Isometry3d& base, const Eigen::Isometry3d& sole) const;

  // The sole in the base frame for the leg angles q (forward kinematics of this leg only).
  Eigen::Isometry3d soleInBase(const LegAngles& q) const;

  int side() const { return side_; }
  const std::array<int, 6>& jointIndices() const { return joint_; }  // model joint indices
  double lower(int i) const { return lower_[i]; }
  double upper(int i) const { return upper_[i]; }
  const Eigen::Vector3d& hip() const { return hip_; }  // hip point in the base frame
  double thigh() const { return thigh_; }
  double shin() const { return shin_; }
  double ankleToSole() const { return ankle_to_sole_; }

 private:
  int side_;
  std::array<int, 6> joint_;
  std::array<double, 6> lower_, upper_;
  Eigen::Vector3d hip_;
  double thigh_, shin_, ankle_to_sole_;
};

}  // namespace ode_humanoid_sim
