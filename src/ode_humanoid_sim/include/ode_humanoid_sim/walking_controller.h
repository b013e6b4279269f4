// The humanoid's walking controller (ROS-free): a footstep plan in, joint targets out, once per
// control step, from what the robot senses (WalkingSensors: encoders, foot force sensors, the
// base's state estimate) and nothing else.
//
// Pattern: the ZMP reference runs from foot to foot along the plan (double support: from the
// last stance foot to the next; single support: on the stance foot); ZMP preview control of
// the cart-table model turns it into a CoM trajectory; the swing foot follows a lifted
// minimum-jerk path to its target (bulging out around the stance foot where it would come too
// near); the base follows the CoM (whole-body CoM of the URDF, the legs posed by analytic IK).
// Feedback: the torso attitude (the estimate's tilt) turns the stance ankles against it; the
// stance sole's measured centre of pressure (its force sensor's) is pulled to the planned ZMP
// by foot damping control; an
// integral of the leg joints' tracking errors makes up for the joints ODE's iterative solver
// leaves short under load. The measured ZMP (both soles) is an output.
//
// Frames: plans, the base estimate and so the soles (the base through the legs' forward
// kinematics) are in odom; the ZMP and CoM too.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "ril_common/footsteps.h"
#include "ode_humanoid_sim/leg_ik.h"
#include "ode_humanoid_sim/preview_control.h"
#include "ode_humanoid_sim/robot_model.h"
#include "ode_humanoid_sim/walking_sensors.h"

namespace ode_humanoid_sim {

// Walking parameters, with their defaults. WalkingController checks them once, at construction.
struct WalkingOptions {
  double base_height = 0.225;          // m, base_link above the ground while walking (knees bent)
  double step_height = 0.025;          // m, lift of the swing sole at mid-swing
  double double_support_ratio = 0.25;  // (0, 1): share of each step spent with both feet down
  double start_time = 0.5;             // s, ZMP held between the feet before the first step
  double final_time = 0.5;             // s, ZMP back between the feet after the last step
  double settle_time = 0.5;            // s, then the robot counts as standing
  double init_time = 1.0;              // s, from the posture at the first update to walking height
  double zmp_inset = 0.02;             // m, ZMP reference this far inside the foot centre
  double preview_dt = 0.005;           // s, preview control period (a multiple of the physics step)
  double preview_time = 1.6;           // s, preview horizon
  double zmp_weight = 1.0;             // Q_e of the preview controller
  double jerk_weight = 1e-6;           // R of the preview controller
  double servo_gain = 60.0;            // 1/s: the simulator's ServoOptions::gain (velocity feed-forward)
  double joint_integral_gain = 20.0;  // 1/s: integral of the leg joints' tracking errors (0: off)
  double attitude_gain = 0.3;          // rad/rad: torso tilt into the stance ankles (0: off; 0.6
                                       // rocked the robot standing on the IMU's tilt)
  double heading_gain = 0.0;           // rad/rad: torso heading error into the swing hip yaw (0: off)
  double cop_gain = 8.0;               // rad/s per m of CoP error: stance-foot damping control (0: off)
  double max_tilt = 0.6;               // rad, torso tilt from upright beyond which it has fallen
  double min_base_height = 0.14;       // m, base height above the ground below which it has fallen
  double contact_force = 5.0;          // N, vertical sole force from which a foot is on the ground
};

enum class WalkingState { kStanding, kWalking, kStopping, kFallen };
enum class SupportPhase { kDouble, kLeft, kRight };  // kLeft: standing on the left foot only
const char* toString(WalkingState s);
const char* toString(SupportPhase s);

struct ExecutedStep {
  int index = -1;        // in the plan
  ril_common::Footstep commanded;
  ril_common::Pose2 measured;        // the sole in odom, at the end of the double support after touch-down
  double touchdown_time = 0.0;  // s, sim time at the end of the swing
};

struct PlanStatus {
  bool accepted = false;
  int step = -1;        // refused for a step: its plan index; else -1
  std::string limit;    // the step limit broken (a key of step_limits.yaml), or "" for other reasons
  std::string message;  // why, in words (ril_common::StepViolation::message for a broken limit)
  bool ready = true;    // false: not started yet (no update): nothing was checked, try again
};

class WalkingController {
 public:
  // Throws std::invalid_argument naming a bad option, ModelError if the model lacks the legs.
  WalkingController(const RobotModel& model, const ril_common::StepLimits& limits, const WalkingOptions& options = {});

  // Once per control step (the simulator's physics step): writes the targets of all joints
  // (by model joint index) to joint_targets.
  void update(const WalkingSensors& sensors, std::vector<double>* joint_targets);

  // A new plan. Standing: walks it from its step 0 (executedSteps() starts anew; the first
  // step waits for the walking posture, init_time after the first update). Walking: replaces
  // the steps not started yet, as replacePlan(nextStepIndex(), plan.steps). Refused (nothing
  // changes) if a step breaks the limits, or before the first update() (the feet are not
  // known yet) or while the sensors say the base estimate is not ready (both: ready false,
  // try again), or fallen.
  PlanStatus setPlan(const ril_common::FootstepPlan& plan);
  // Replaces the steps from plan index from_step on (and drops the ones after) by `steps`;
  // from_step must not be below nextStepIndex() (a started step runs to its end) nor above the
  // plan's size. Taken over at the next step boundary.
  PlanStatus replacePlan(int from_step, const std::vector<ril_common::Footstep>& steps);
  // Finish the current step, bring the other foot beside it, stand.
  void requestStop();
  // After the simulator put the robot somewhere anew: forget everything, start over.
  void reset();

  WalkingState state() const;
  // A plan would be taken now (not refused as not ready): updated, the base estimate ready, not fallen.
  bool ready() const { return initialized_ && base_ready_ && !fallen_; }
  const std::string& fallReason() const { return fall_reason_; }
  SupportPhase supportPhase() const;
  const std::vector<ExecutedStep>& executedSteps() const { return executed_; }
  const std::vector<ril_common::Footstep>& plan() const { return steps_; }
  int nextStepIndex() const;  // the first step not started
  int currentStep() const;    // the step under way, -1 if none
  // In odom (m): the ZMP reference now, the ZMP measured at the soles (NaN with no contact),
  // the CoM reference.
  Eigen::Vector2d plannedZmp() const { return zmp_planned_; }
  Eigen::Vector2d measuredZmp() const { return zmp_measured_; }
  Eigen::Vector2d plannedCom() const { return com_planned_; }
  ril_common::Pose2 footReference(ril_common::Foot f) const { return foot_[static_cast<int>(f)]; }
  double comHeight() const { return preview_.options().com_height; }
  int ikFailures() const { return ik_failures_; }  // IK solves that were not exact
  const WalkingOptions& options() const { return options_; }
  const ril_common::StepLimits& limits() const { return limits_; }

 private:
  enum class Phase { kStand, kPrep, kDouble, kSingle, kFinal };
  struct Knot {
    double t;
    Eigen::Vector2d p;
  };

  Eigen::Vector2d footCentre(const ril_common::Pose2& sole, int side, double inset) const;
  Eigen::Vector2d middle(const ril_common::Pose2 feet[2]) const;
  void buildReference(double now);
  Eigen::Vector2d zmpAt(double t) const;
  double ssTime(int i) const;
  double dsTime(int i) const;
  Eigen::Vector3d comInBase(const std::vector<double>& q) const;
  void senseSoles(const WalkingSensors& s);  // sole_in_odom_ from the base estimate and the encoders
  ril_common::Pose2 measuredSole(int side) const;
  void measureFeet();  // foot_ from the sensed soles
  void advancePhase(double t);
  void measureZmp(const WalkingSensors& s);
  bool checkFall(const WalkingSensors& s);
  PlanStatus accept(int from_step, const std::vector<ril_common::Footstep>& steps);
  void appendClosingStep();
  void startPrep();
  PlanStatus notTaking() const;  // why no plan is taken: not initialized (not ready) or fallen
  void planSwing();
  ril_common::Pose2 swingPose(double h) const;   // the straight path, h in [0, 1]
  ril_common::Pose2 swingBulge(double s) const;  // sideways offset at swing phase s in [0, 1]
  // The pieces of update(), in its order.
  void initialize(const WalkingSensors& s);
  Eigen::Vector2d previewCom(double t);
  double soleTargets(double t, Eigen::Isometry3d sole[2]) const;  // returns the base's heading
  std::vector<double> legJoints(double t, double yaw, const Eigen::Isometry3d sole[2], const Eigen::Vector2d& com);
  void servoTargets(const std::vector<double>& qd, const std::vector<double>& q, double dt);
  void attitudeFeedback(const Eigen::Isometry3d& base, double yaw);
  void headingFeedback(const Eigen::Isometry3d& base, double yaw);
  void footDamping(double dt);

  RobotModel model_;
  ril_common::StepLimits limits_;
  WalkingOptions options_;
  LegKinematics legs_[2];
  ZmpPreviewController preview_;
  double total_mass_ = 0.0;
  int sole_link_[2];
  Eigen::Isometry3d sole_in_odom_[2];  // as sensed at this update

  bool initialized_ = false;
  bool base_ready_ = false;  // the last update's WalkingSensors::base_ready
  double init_start_ = 0.0, init_height_ = 0.0;
  double last_t_ = 0.0;
  double prev_update_t_ = 0.0;
  std::vector<double> q_des_, out_, init_q_;
  std::vector<bool> leg_joint_;  // by model joint index
  double joint_offset_[2][6] = {};
  double ankle_offset_[2][2] = {};  // rad, damping control: pitch, roll
  Eigen::Vector2d foot_cop_[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // in the sole frame
  double foot_fz_[2] = {0, 0};  // N

  // Preview control, x and y.
  CartState cart_[2];
  Eigen::Vector3d cart_at_sample_[2];
  double jerk_[2] = {0, 0};
  double sample_t_ = 0.0, next_sample_t_ = 0.0;
  std::vector<double> ref_[2];

  // Plan execution.
  Phase phase_ = Phase::kStand;
  double phase_start_ = 0.0;
  int step_ = 0;  // the step under way (kDouble, kSingle) or next (kStand, kPrep, kFinal)
  std::vector<ril_common::Footstep> steps_;
  ril_common::Pose2 foot_[2];
  ril_common::Pose2 swing_start_;
  double bulge_ = 0.0;  // m, the swing path's outward bulge at mid-swing
  Eigen::Vector2d zmp_from_ = Eigen::Vector2d::Zero();  // ZMP reference where the phase began
  std::vector<Knot> knots_;
  bool stopping_ = false;
  int pending_measure_ = -1;  // executed step whose sole pose is measured at the next boundary
  double pending_touchdown_ = 0.0;

  std::vector<ExecutedStep> executed_;
  bool fallen_ = false;
  std::string fall_reason_;
  Eigen::Vector2d zmp_planned_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp_measured_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_planned_ = Eigen::Vector2d::Zero();
  int ik_failures_ = 0;
};

}  // namespace ode_humanoid_sim
