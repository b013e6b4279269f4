// Footstep plans and the kinematic limits of a step, shared by the walking controller and the
// footstep planner (both read config/step_limits.yaml). ROS-free.
#pragma once

#include <string>
#include <vector>

namespace ril_common {

enum class Foot { kLeft = 0, kRight = 1 };
inline Foot other(Foot f) { return f == Foot::kLeft ? Foot::kRight : Foot::kLeft; }
inline const char* toString(Foot f) { return f == Foot::kLeft ? "left" : "right"; }

// A pose on the ground: x, y (m) and heading yaw (rad), here of a sole frame in odom.
struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

// Pose b seen from pose a, and a composed with a relative pose d.
Pose2 relative(const Pose2& a, const Pose2& b);
Pose2 compose(const Pose2& a, const Pose2& d);
double wrapAngle(double a);  // to (-pi, pi]

struct Footstep {
  Foot foot = Foot::kLeft;  // the foot that moves (swings) in this step
  Pose2 target;             // its sole pose in odom after the step
  double duration = 0.5;    // s, the whole step: the weight shift (double support) and the swing
};

struct FootstepPlan {
  std::vector<Footstep> steps;
};

// Kinematic limits of one step, relative to the stance sole (the foot that does not move),
// as described in config/step_limits.yaml. Lengths in m, angles in rad, times in s.
struct StepLimits {
  double max_forward = 0.08;          // swing sole ahead of the stance sole, along its heading
  double max_backward = 0.04;         // ... behind it
  double max_lateral = 0.05;          // sideways, outwards, beyond the standing separation
  double max_yaw = 0.35;              // |heading change| of the swing sole against the stance sole
  double min_separation = 0.005;      // gap between the two foot outlines (and the swing sole on its side)
  double standing_separation = 0.10;  // sideways distance of the soles standing side by side
  double foot_length = 0.16;          // foot outline: a box foot_length x foot_width, centred
  double foot_width = 0.09;           //   foot_front_offset ahead of the sole frame
  double foot_front_offset = 0.02;
  double min_duration = 0.3;          // of a step
  double max_duration = 3.0;
  double max_foot_speed = 0.28;       // m/s: swing sole's travel (start to target) / duration
};

// Reads the limits from a YAML file with the keys above. Throws std::runtime_error naming the
// file and the key if the file cannot be read, a key is missing or not a number, or a value
// is out of range (negative, or min_duration > max_duration).
StepLimits loadStepLimits(const std::string& path);

// The first step that breaks a limit. `limit` names the limit by its YAML key; `message` is
//   "step <index> (<left|right> foot): <quantity> <value> breaks <limit> <bound>"
// e.g. "step 3 (left foot): forward step 0.120 m breaks max_forward 0.080 m".
struct StepViolation {
  int step = -1;  // plan index (as numbered by the caller's first_index); -1: no violation
  std::string limit;
  double value = 0.0, bound = 0.0;
  std::string message;
  bool ok() const { return step < 0; }
};

// Checks steps one after the other, each against the stance sole at that time: the feet start
// at `left` and `right` (sole poses in odom) and each step moves its foot to its target.
// Steps are numbered from first_index in the result.
StepViolation checkSteps(const StepLimits& limits, const Pose2& left, const Pose2& right,
                         const std::vector<Footstep>& steps, int first_index = 0);

// The smallest distance between the outlines of two feet at sole poses a and b (m; negative
// when they overlap: minus the depth along the separating direction).
double footGap(const StepLimits& limits, const Pose2& a, const Pose2& b);

}  // namespace ril_common
