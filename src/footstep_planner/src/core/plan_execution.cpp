#include "footstep_planner/plan_execution.h"

#include <algorithm>

namespace footstep_planner {

bool executable(PlanStatus status, bool approximate_too) {
  return status == PlanStatus::kSolved || (status == PlanStatus::kApproximate && approximate_too);
}

void PlanExecution::setStanding(const ril_common::Pose2& left, const ril_common::Pose2& right) {
  sole_[int(ril_common::Foot::kLeft)] = left;
  sole_[int(ril_common::Foot::kRight)] = right;
  has_stance_ = true;
  steps_.clear();
  executed_ = next_step_ = 0;
  walking_ = false;
}

void PlanExecution::planAccepted(const std::vector<ril_common::Footstep>& steps, int replace_from, double time) {
  if (replace_from < 0 || !walking_) {
    steps_ = steps;
    executed_ = next_step_ = 0;
  } else {
    steps_.resize(std::min<size_t>(replace_from, steps_.size()));
    steps_.insert(steps_.end(), steps.begin(), steps.end());
  }
  walking_ = !steps_.empty();
  seen_walking_ = false;
  accepted_time_ = time;
}

void PlanExecution::stepExecuted(int index, ril_common::Foot foot, const ril_common::Pose2& measured) {
  sole_[int(foot)] = measured;
  if (index >= 0 && index < static_cast<int>(steps_.size())) {
    executed_ = std::max(executed_, index + 1);
    next_step_ = std::max(next_step_, executed_);
  }
}

void PlanExecution::status(int next_step, bool walking, double time, const ril_common::Pose2* soles) {
  if (time < accepted_time_) return;
  if (walking) {
    seen_walking_ = true;
    next_step_ = std::max(next_step_, next_step);
  } else if (walking_ && seen_walking_) {
    // Done (or stopped): the next plan starts from the feet measured again.
    steps_.clear();
    executed_ = next_step_ = 0;
    walking_ = false;
    has_stance_ = false;
  }
  if (!walking_ && soles) setStanding(soles[0], soles[1]);
}

Stance PlanExecution::replanStance(int lead) const {
  Stance s;
  ril_common::Pose2 sole[2] = {sole_[0], sole_[1]};
  if (walking_) {
    const int k = std::min<int>(std::max(next_step_, executed_) + std::max(lead, 0), steps_.size());
    for (int i = executed_; i < k; ++i) sole[int(steps_[i].foot)] = steps_[i].target;
    s.replace_from = k;
    if (k > 0) s.first_foot = int(ril_common::other(steps_[k - 1].foot));
  }
  s.left = sole[int(ril_common::Foot::kLeft)];
  s.right = sole[int(ril_common::Foot::kRight)];
  return s;
}

int PlanExecution::firstBlockedStep(int from, const std::function<bool(const ril_common::Footstep&)>& is_free) const {
  for (int i = std::max(from, 0); i < static_cast<int>(steps_.size()); ++i)
    if (!is_free(steps_[i])) return i;
  return -1;
}

}  // namespace footstep_planner
