// What the walking controller has done of the footstep plan it was given, and where a new or
// re-made plan starts (ROS-free). The node keeps one of these: it hears the controller's
// executed steps and status, and asks it for the stance to plan from.
#pragma once

#include <functional>
#include <vector>

#include "footstep_planner/footstep_search.h"
#include "ril_common/footsteps.h"

namespace footstep_planner {

using ril_common::Foot;
using ril_common::Footstep;
using ril_common::Pose2;

// Where a plan starts: both soles, and the foot that must move first (-1: either).
struct Stance {
  Pose2 left, right;
  int first_foot = -1;
  // -1: a new plan, walked from its step 0 (the robot stands); k >= 0: it replaces the
  // current plan from step k on (FootstepPlan::replace_from).
  int replace_from = -1;
};

// Whether a plan of this status is handed to the controller: a solved one, and an approximate
// one (ending at the closest reachable stance) when `approximate_too`.
bool executable(PlanStatus status, bool approximate_too);

class PlanExecution {
 public:
  // The robot stands with its soles here (and has no plan): measured, e.g. from tf.
  void setStanding(const Pose2& left, const Pose2& right);
  // Whether the stance is known: not before setStanding() or a standing status with the
  // soles, and not once a plan is done without one (the feet are to be measured again).
  bool hasStance() const { return has_stance_; }

  // The controller took `steps` as the plan from step `replace_from` on (-1: a new plan) at
  // time `time` (s).
  void planAccepted(const std::vector<Footstep>& steps, int replace_from, double time);
  // The controller executed plan step `index` with `foot`, whose sole was measured at
  // `measured` (steps it adds itself, such as closing the feet, have indices past the plan).
  void stepExecuted(int index, Foot foot, const Pose2& measured);
  // The controller's status at `time` (s): the first step not started, whether it walks (a
  // plan under way) or stands, and where it has the soles (`soles`: left, right; nullptr if it
  // does not say). Standing, those soles are the stance: the controller checks a new plan's
  // first step against its own measure of the feet, which a standing robot that slips
  // changes, and which differs from tf's by the odometry's drift. A status from before the
  // last plan was taken is ignored, and so is "standing" until the controller has been seen
  // walking the plan (a status sent just before it took the plan may be stamped a little
  // after the time the planner saw).
  void status(int next_step, bool walking, double time, const Pose2* soles = nullptr);

  bool walking() const { return walking_; }
  const std::vector<Footstep>& steps() const { return steps_; }
  int nextStep() const { return next_step_; }

  // Where a new plan would start now: standing, from the measured soles; walking, from the
  // stance after the steps before the first one not started (executed steps as measured,
  // the others as planned), `lead` steps further on when the caller needs more time.
  Stance replanStance(int lead = 0) const;

  // The first step from `from` on that `is_free` rejects, or -1 if none: to see whether a
  // changed map blocks the rest of the plan.
  int firstBlockedStep(int from, const std::function<bool(const Footstep&)>& is_free) const;

  // A plan the controller refused is worth making again from one step later (replanStance's
  // lead + 1) if it named no step (no limit broken: a step started while the plan was made)
  // and the robot walks. A plan is tried at most kPlanAttempts times so.
  static constexpr int kPlanAttempts = 2;
  bool retryRefused(int refused_step) const { return refused_step < 0 && walking_; }

 private:
  bool has_stance_ = false;
  Pose2 sole_[2];          // the soles as last measured
  std::vector<Footstep> steps_;
  int executed_ = 0;       // steps of the plan executed (and measured into sole_)
  int next_step_ = 0;      // the first step not started, as the controller last said
  bool walking_ = false;
  bool seen_walking_ = false;  // a status has said "walking" since the plan was taken
  double accepted_time_ = -1e300;
};

}  // namespace footstep_planner
