#include "ode_humanoid_sim/walking_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>


namespace ode_humanoid_sim {

using ril_common::wrapAngle;

namespace {

const WalkingOptions& checked(const WalkingOptions& o) {
  const auto bad = [](const std::string& what) { throw std::invalid_argument("walking options: " + what); };
  const auto positive = [&](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) bad(std::string(name) + " must be > 0");
  };
  const auto nonneg = [&](double v, const char* name) {
    if (!(v >= 0) || !std::isfinite(v)) bad(std::string(name) + " must be >= 0");
  };
  positive(o.base_height, "base_height");
  nonneg(o.step_height, "step_height");
  if (!(o.double_support_ratio > 0 && o.double_support_ratio < 1)) bad("double_support_ratio must be in (0, 1)");
  nonneg(o.start_time, "start_time");
  positive(o.final_time, "final_time");
  nonneg(o.settle_time, "settle_time");
  positive(o.init_time, "init_time");
  nonneg(o.zmp_inset, "zmp_inset");
  positive(o.preview_dt, "preview_dt");
  positive(o.preview_time, "preview_time");
  positive(o.servo_gain, "servo_gain");
  nonneg(o.attitude_gain, "attitude_gain");
  nonneg(o.heading_gain, "heading_gain");
  nonneg(o.cop_gain, "cop_gain");
  positive(o.max_tilt, "max_tilt");
  nonneg(o.min_base_height, "min_base_height");
  nonneg(o.contact_force, "contact_force");
  return o;
}

double smooth(double s) {  // minimum-jerk 0 -> 1
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10 - 15 * s + 6 * s * s);
}

// How far the swing foot has come along its way (0 -> 1) at the share s of the swing: it
// moves between 10 % and 90 % of the swing (walk_robustness_bench: ending its way at 75 %
// and coming straight down for the rest made more random walks fall, flat or on bumps).
double swingProgress(double s) { return smooth((s - 0.1) / 0.8); }

Eigen::Isometry3d toPose3(const ril_common::Pose2& p, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.x, p.y, z);
  return t;
}

ril_common::Pose2 toPose2(const Eigen::Isometry3d& t) {  // on the ground, heading of the x axis
  const Eigen::Vector3d x = t.linear().col(0);
  return {t.translation().x(), t.translation().y(), std::atan2(x.y(), x.x())};
}

PreviewOptions previewOptions(const RobotModel& model, const WalkingOptions& o, const LegKinematics legs[2],
                              const ril_common::StepLimits& limits) {
  // The CoM height of the walking posture: feet side by side, base at base_height.
  std::vector<double> q(model.joints().size(), 0.0);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = o.base_height;
  for (int s = 0; s < 2; ++s) {
    ril_common::Pose2 sole{0, (s == 0 ? 0.5 : -0.5) * limits.standing_separation, 0};
    const LegIkResult r = legs[s].solve(base, toPose3(sole, 0));
    if (r.status != IkStatus::kExact)
      throw std::invalid_argument(std::string("walking options: base_height: the legs cannot stand there (") +
                                  toString(r.status) + ")");
    for (int i = 0; i < 6; ++i) q[legs[s].jointIndices()[i]] = r.q[i];
  }
  const auto poses = model.forwardKinematics(q);
  double m = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t l = 0; l < poses.size(); ++l) {
    m += model.links()[l].mass;
    c += model.links()[l].mass * (poses[l] * model.links()[l].com);
  }
  PreviewOptions p;
  p.dt = o.preview_dt;
  p.preview_time = o.preview_time;
  p.zmp_weight = o.zmp_weight;
  p.jerk_weight = o.jerk_weight;
  p.com_height = o.base_height + c.z() / m;
  return p;
}

}  // namespace

const char* toString(WalkingState s) {
  switch (s) {
    case WalkingState::kStanding: return "standing";
    case WalkingState::kWalking: return "walking";
    case WalkingState::kStopping: return "stopping";
    case WalkingState::kFallen: return "fallen";
  }
  return "?";
}

const char* toString(SupportPhase s) {
  switch (s) {
    case SupportPhase::kDouble: return "double support";
    case SupportPhase::kLeft: return "left support";
    case SupportPhase::kRight: return "right support";
  }
  return "?";
}

WalkingController::WalkingController(const RobotModel& model, const ril_common::StepLimits& limits,
                                     const WalkingOptions& options)
    : model_(model),
      limits_(limits),
      options_(checked(options)),
      legs_{LegKinematics(model, 0), LegKinematics(model, 1)},
      preview_(previewOptions(model, options, legs_, limits)) {
  total_mass_ = model_.totalMass();
  leg_joint_.assign(model_.joints().size(), false);
  for (const LegKinematics& leg : legs_)
    for (int j : leg.jointIndices()) leg_joint_[j] = true;
  sole_link_[0] = model_.linkIndex("l_sole");
  sole_link_[1] = model_.linkIndex("r_sole");
  if (sole_link_[0] < 0 || sole_link_[1] < 0)
    throw ModelError(model_.name(), "walking needs the REP-120 frames l_sole and r_sole");
  for (auto& r : ref_) r.resize(preview_.horizon() + 1);
}

void WalkingController::reset() {
  initialized_ = false;
  base_ready_ = false;
  phase_ = Phase::kStand;
  steps_.clear();
  knots_.clear();
  executed_.clear();
  stopping_ = fallen_ = false;
  fall_reason_.clear();
  pending_measure_ = -1;
  step_ = 0;
  for (auto& leg : joint_offset_) std::fill(std::begin(leg), std::end(leg), 0.0);
  for (auto& a : ankle_offset_) a[0] = a[1] = 0.0;
  foot_fz_[0] = foot_fz_[1] = 0.0;
}

WalkingState WalkingController::state() const {
  if (fallen_) return WalkingState::kFallen;
  if (phase_ == Phase::kStand) return WalkingState::kStanding;
  return stopping_ ? WalkingState::kStopping : WalkingState::kWalking;
}

SupportPhase WalkingController::supportPhase() const {
  if (phase_ != Phase::kSingle) return SupportPhase::kDouble;
  return steps_[step_].foot == ril_common::Foot::kLeft ? SupportPhase::kRight : SupportPhase::kLeft;
}

int WalkingController::nextStepIndex() const {
  return phase_ == Phase::kDouble || phase_ == Phase::kSingle ? step_ + 1 : step_;
}

int WalkingController::currentStep() const {
  return phase_ == Phase::kDouble || phase_ == Phase::kSingle ? step_ : -1;
}

double WalkingController::dsTime(int i) const { return options_.double_support_ratio * steps_[i].duration; }
double WalkingController::ssTime(int i) const { return steps_[i].duration - dsTime(i); }

Eigen::Vector2d WalkingController::footCentre(const ril_common::Pose2& sole, int side, double inset) const {
  const ril_common::Pose2 c = compose(sole, {limits_.foot_front_offset, (side == 0 ? -1.0 : 1.0) * inset, 0});
  return {c.x, c.y};
}

Eigen::Vector2d WalkingController::middle(const ril_common::Pose2 feet[2]) const {
  return 0.5 * (footCentre(feet[0], 0, 0) + footCentre(feet[1], 1, 0));
}

// The ZMP reference as knots of a piecewise linear function of time, from the current phase
// to the end of the plan (held after the last knot).
void WalkingController::buildReference(double now) {
  knots_.clear();
  ril_common::Pose2 feet[2] = {foot_[0], foot_[1]};
  double t = phase_start_;
  int first = step_;
  switch (phase_) {
    case Phase::kStand:
      knots_.push_back({now, middle(feet)});
      if (now < init_start_ + options_.init_time) {  // from where the CoM was at the start
        knots_.front() = {init_start_, zmp_from_};
        knots_.push_back({init_start_ + options_.init_time, middle(feet)});
      }
      return;
    case Phase::kPrep:
      knots_.push_back({t, zmp_from_});
      t += options_.start_time;
      knots_.push_back({t, middle(feet)});
      break;
    case Phase::kDouble:
      knots_.push_back({t, zmp_from_});
      break;
    case Phase::kSingle: {
      const int stance = 1 - static_cast<int>(steps_[step_].foot);
      const Eigen::Vector2d c = footCentre(feet[stance], stance, options_.zmp_inset);
      knots_.push_back({t, c});
      t += ssTime(step_);
      knots_.push_back({t, c});
      feet[static_cast<int>(steps_[step_].foot)] = steps_[step_].target;
      first = step_ + 1;
      break;
    }
    case Phase::kFinal:
      knots_.push_back({t, zmp_from_});
      knots_.push_back({t + options_.final_time, middle(feet)});
      return;
  }
  // In kDouble the current step's double support began at phase_start_ (t).
  for (int j = first; j < static_cast<int>(steps_.size()); ++j) {
    const int stance = 1 - static_cast<int>(steps_[j].foot);
    const Eigen::Vector2d c = footCentre(feet[stance], stance, options_.zmp_inset);
    knots_.push_back({t + dsTime(j), c});
    knots_.push_back({t + steps_[j].duration, c});
    t += steps_[j].duration;
    feet[static_cast<int>(steps_[j].foot)] = steps_[j].target;
  }
  knots_.push_back({t + options_.final_time, middle(feet)});
}

Eigen::Vector2d WalkingController::zmpAt(double t) const {
  if (knots_.empty()) return Eigen::Vector2d::Zero();
  if (t <= knots_.front().t) return knots_.front().p;
  for (size_t i = 1; i < knots_.size(); ++i) {
    if (t < knots_[i].t) {
      const Knot& a = knots_[i - 1];
      const Knot& b = knots_[i];
      const double s = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
      return a.p + s * (b.p - a.p);
    }
  }
  return knots_.back().p;
}

Eigen::Vector3d WalkingController::comInBase(const std::vector<double>& q) const {
  const auto poses = model_.forwardKinematics(q);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t l = 0; l < poses.size(); ++l) c += model_.links()[l].mass * (poses[l] * model_.links()[l].com);
  return c / total_mass_;
}

ril_common::Pose2 WalkingController::measuredSole(int side) const { return toPose2(sole_in_odom_[side]); }

// Standing, the feet are where they stood when the robot came to stand (at the first update,
// and settle_time after a plan's last step): a robot that slipped round on the ground (after a
// turn) starts its next plan from there, not from where its last steps were set down, and
// keeps its torso on them instead of turning the next swing foot by the whole slip. Not at
// every update: the soles, measured through the legs' joints, give way as the servos do under
// load, and references that followed them would feed that back into the servos' targets
// (standing shook itself over); nor when a plan comes, which was planned from them.
void WalkingController::measureFeet() {
  for (int s = 0; s < 2; ++s) foot_[s] = measuredSole(s);
}

void WalkingController::senseSoles(const WalkingSensors& s) {
  const auto poses = model_.forwardKinematics(s.q);
  const Eigen::Isometry3d odom_from_root = s.base_in_odom * poses[model_.root()].inverse();
  for (int side = 0; side < 2; ++side) sole_in_odom_[side] = odom_from_root * poses[sole_link_[side]];
}

PlanStatus WalkingController::setPlan(const ril_common::FootstepPlan& plan) {
  // Standing, or about to start a plan from standing: the numbering starts anew.
  const bool fresh = phase_ == Phase::kStand || (phase_ == Phase::kPrep && step_ == 0 && pending_measure_ < 0);
  if (!fresh) return replacePlan(nextStepIndex(), plan.steps);
  if (!initialized_ || !base_ready_ || fallen_) return notTaking();
  const ril_common::StepViolation v = checkSteps(limits_, foot_[0], foot_[1], plan.steps, 0);
  if (!v.ok()) return {false, v.step, v.limit, v.message};
  steps_ = plan.steps;
  step_ = 0;
  executed_.clear();
  stopping_ = false;
  if (!steps_.empty() && phase_ == Phase::kStand) startPrep();
  if (steps_.empty()) phase_ = Phase::kStand;
  buildReference(last_t_);
  return {true, -1, "", "accepted"};
}

PlanStatus WalkingController::notTaking() const {
  if (fallen_) return {false, -1, "", "fallen: " + fall_reason_};
  if (!initialized_) return {false, -1, "", "not initialized: call update() first", false};
  return {false, -1, "", "the base estimate is not ready yet (the state estimator calibrates standing)", false};
}

void WalkingController::startPrep() {
  zmp_from_ = zmp_planned_;
  phase_ = Phase::kPrep;
  // The first weight shift waits for the walking posture (init_time after the first update).
  phase_start_ = std::max(last_t_, init_start_ + options_.init_time - options_.start_time);
}

PlanStatus WalkingController::replacePlan(int from_step, const std::vector<ril_common::Footstep>& steps) {
  if (!initialized_ || fallen_) return notTaking();
  if (from_step < nextStepIndex())
    return {false, -1, "",
            "step " + std::to_string(from_step) + " has started already: replace from step " +
                std::to_string(nextStepIndex()) + " on"};
  if (from_step > static_cast<int>(steps_.size()))
    return {false, -1, "",
            "the plan has " + std::to_string(steps_.size()) + " steps: cannot replace from step " +
                std::to_string(from_step)};
  return accept(from_step, steps);
}

PlanStatus WalkingController::accept(int from_step, const std::vector<ril_common::Footstep>& steps) {
  // The feet where the kept steps leave them.
  ril_common::Pose2 feet[2] = {foot_[0], foot_[1]};
  for (int j = step_; j < from_step; ++j) feet[static_cast<int>(steps_[j].foot)] = steps_[j].target;
  const ril_common::StepViolation v = checkSteps(limits_, feet[0], feet[1], steps, from_step);
  if (!v.ok()) return {false, v.step, v.limit, v.message};
  steps_.resize(from_step);
  steps_.insert(steps_.end(), steps.begin(), steps.end());
  stopping_ = false;
  if ((phase_ == Phase::kStand || phase_ == Phase::kFinal) && step_ < static_cast<int>(steps_.size())) startPrep();
  buildReference(last_t_);
  return {true, -1, "", "accepted"};
}

void WalkingController::appendClosingStep() {
  // After the last kept step, the other foot goes beside the last one moved.
  ril_common::Pose2 feet[2] = {foot_[0], foot_[1]};
  for (int j = step_; j < static_cast<int>(steps_.size()); ++j)
    feet[static_cast<int>(steps_[j].foot)] = steps_[j].target;
  const ril_common::Foot last = steps_.empty() ? ril_common::Foot::kLeft : steps_.back().foot;
  const int l = static_cast<int>(last), o = 1 - l;
  const ril_common::Pose2 beside = compose(feet[l], {0, (o == 0 ? 1.0 : -1.0) * limits_.standing_separation, 0});
  const ril_common::Pose2 d = relative(feet[o], beside);
  if (std::hypot(d.x, d.y) < 0.005 && std::abs(d.yaw) < 0.02) return;  // together already
  ril_common::Footstep close;
  close.foot = other(last);
  close.target = beside;
  close.duration = steps_.empty() ? 0.5 : steps_.back().duration;
  steps_.push_back(close);
}

ril_common::Pose2 WalkingController::swingPose(double h) const {
  const ril_common::Pose2& a = swing_start_;
  const ril_common::Pose2& b = steps_[step_].target;
  return {a.x + h * (b.x - a.x), a.y + h * (b.y - a.y), a.yaw + h * wrapAngle(b.yaw - a.yaw)};
}

ril_common::Pose2 WalkingController::swingBulge(double s) const {
  // Sideways, away from the stance foot (in the swing foot's own frame), with the lift: only
  // off the ground, most at mid-swing.
  const int side = static_cast<int>(steps_[step_].foot);
  return {0, (side == 0 ? 1.0 : -1.0) * bulge_ * std::pow(std::sin(M_PI * std::clamp(s, 0.0, 1.0)), 2), 0};
}

// The swing foot goes from its start to its target in a straight line, turning on the way;
// where that line brings it closer to the stance foot than kClearance (turning steps: the
// heel swings in) it bulges outwards just enough.
void WalkingController::planSwing() {
  constexpr double kClearance = 0.015;
  const int side = static_cast<int>(steps_[step_].foot);
  const ril_common::Pose2& stance = foot_[1 - side];
  bulge_ = 0;
  for (int iter = 0; iter < 8; ++iter) {
    double worst = 1e9;
    for (int k = 1; k < 20; ++k) {
      const double s = k / 20.0;
      worst = std::min(worst, footGap(limits_, compose(swingPose(swingProgress(s)), swingBulge(s)), stance));
    }
    if (worst >= kClearance) break;
    bulge_ += kClearance - worst + 0.002;
  }
  bulge_ = std::min(bulge_, 0.03);
}

void WalkingController::requestStop() {
  if (fallen_) return;
  switch (phase_) {
    case Phase::kStand:
      return;
    case Phase::kPrep:
      steps_.resize(step_);
      phase_ = Phase::kFinal;
      zmp_from_ = zmp_planned_;
      phase_start_ = last_t_;
      stopping_ = true;
      break;
    case Phase::kFinal:
      steps_.resize(step_);
      stopping_ = true;
      break;
    case Phase::kDouble:
    case Phase::kSingle:
      steps_.resize(step_ + 1);
      appendClosingStep();
      stopping_ = true;
      break;
  }
  buildReference(last_t_);
}

bool WalkingController::checkFall(const WalkingSensors& s) {
  const Eigen::Isometry3d& base = s.base_in_odom;
  const double tilt = std::acos(std::clamp(base.linear()(2, 2), -1.0, 1.0));
  char buf[160];
  if (tilt > options_.max_tilt) {
    std::snprintf(buf, sizeof buf, "torso tilt %.3f rad beyond max_tilt %.3f rad", tilt, options_.max_tilt);
  } else if (base.translation().z() < options_.min_base_height) {
    std::snprintf(buf, sizeof buf, "base height %.3f m below min_base_height %.3f m", base.translation().z(),
                  options_.min_base_height);
  } else {
    return false;
  }
  fallen_ = true;
  fall_reason_ = buf;
  return true;
}

void WalkingController::measureZmp(const WalkingSensors& sensors) {
  // Each sole's centre of pressure from its force sensor (filtered over 10 steps for the
  // damping control), and the ZMP of both in odom.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0;
  for (int s = 0; s < 2; ++s) {
    const double fz_before = foot_fz_[s];
    foot_fz_[s] = 0;
    const FootWrench& w = sensors.foot[s];
    if (w.force.z() < options_.contact_force) continue;
    foot_cop_[s] = fz_before > 0 ? Eigen::Vector2d(foot_cop_[s] + 0.1 * (w.cop - foot_cop_[s])) : w.cop;
    foot_fz_[s] = w.force.z();
    sum += w.force.z() * (sole_in_odom_[s] * Eigen::Vector3d(w.cop.x(), w.cop.y(), 0)).head<2>();
    weight += w.force.z();
  }
  if (weight <= 0) {
    zmp_measured_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  // The constraint forces are noisy from step to step: a first-order filter of 10 ms.
  const Eigen::Vector2d now = sum / weight;
  zmp_measured_ = std::isfinite(zmp_measured_.x()) ? Eigen::Vector2d(zmp_measured_ + 0.1 * (now - zmp_measured_)) : now;
}

void WalkingController::advancePhase(double t) {
  const auto measurePending = [&]() {
    if (pending_measure_ < 0) return;
    const ril_common::Footstep& s = steps_[pending_measure_];
    const int side = static_cast<int>(s.foot);
    ExecutedStep e;
    e.index = pending_measure_;
    e.commanded = s;
    e.measured = measuredSole(side);
    e.touchdown_time = pending_touchdown_;
    executed_.push_back(e);
    foot_[side] = e.measured;  // from now on the foot is where odometry sees it
    pending_measure_ = -1;
  };
  for (bool changed = true; changed;) {
    changed = false;
    switch (phase_) {
      case Phase::kStand:
        break;
      case Phase::kPrep:
        if (t >= phase_start_ + options_.start_time) {
          phase_start_ += options_.start_time;
          phase_ = Phase::kDouble;
          zmp_from_ = middle(foot_);
          changed = true;
        }
        break;
      case Phase::kDouble:
        if (t >= phase_start_ + dsTime(step_)) {
          phase_start_ += dsTime(step_);
          measurePending();
          phase_ = Phase::kSingle;
          swing_start_ = foot_[static_cast<int>(steps_[step_].foot)];
          planSwing();
          buildReference(t);
          changed = true;
        }
        break;
      case Phase::kSingle:
        if (t >= phase_start_ + ssTime(step_)) {
          phase_start_ += ssTime(step_);
          const int side = static_cast<int>(steps_[step_].foot);
          foot_[side] = steps_[step_].target;
          pending_measure_ = step_;
          pending_touchdown_ = phase_start_;
          const int stance = 1 - side;
          zmp_from_ = footCentre(foot_[stance], stance, options_.zmp_inset);
          ++step_;
          phase_ = step_ < static_cast<int>(steps_.size()) ? Phase::kDouble : Phase::kFinal;
          buildReference(t);
          changed = true;
        }
        break;
      case Phase::kFinal:
        if (pending_measure_ >= 0 && t >= phase_start_ + options_.final_time) {
          measurePending();
          buildReference(t);
        }
        if (t >= phase_start_ + options_.final_time + options_.settle_time) {
          measureFeet();
          phase_ = Phase::kStand;
          stopping_ = false;
          steps_.resize(step_);
          buildReference(t);
        }
        break;
    }
  }
}

void WalkingController::update(const WalkingSensors& sensors, std::vector<double>* joint_targets) {
  const double t = sensors.t;
  const std::vector<double>& q = sensors.q;
  base_ready_ = sensors.base_ready;
  senseSoles(sensors);
  if (!initialized_) initialize(sensors);
  if (fallen_ || checkFall(sensors)) {
    *joint_targets = q_des_;
    return;
  }
  last_t_ = t;
  advancePhase(t);
  measureZmp(sensors);
  const Eigen::Vector2d com = previewCom(t);
  Eigen::Isometry3d sole[2];
  const double yaw = soleTargets(t, sole);
  const std::vector<double> qd = legJoints(t, yaw, sole, com);
  const double dt = t - prev_update_t_;
  servoTargets(qd, q, dt);
  q_des_ = qd;
  prev_update_t_ = t;
  attitudeFeedback(sensors.base_in_odom, yaw);
  headingFeedback(sensors.base_in_odom, yaw);
  footDamping(dt);
  *joint_targets = out_;
}

// The robot as it stands at the first update: the feet, the CoM.
void WalkingController::initialize(const WalkingSensors& sensors) {
  const double t = sensors.t;
  q_des_ = init_q_ = sensors.q;
  measureFeet();
  init_start_ = t;
  init_height_ = sensors.base_in_odom.translation().z();
  const Eigen::Vector3d com = sensors.base_in_odom * comInBase(sensors.q);
  for (int a = 0; a < 2; ++a) {
    cart_[a] = CartState();
    cart_[a].x(0) = com(a);
    cart_at_sample_[a] = cart_[a].x;
    jerk_[a] = 0;
  }
  sample_t_ = next_sample_t_ = t;
  zmp_from_ = com.head<2>();
  phase_ = Phase::kStand;
  phase_start_ = t;
  last_t_ = t;
  buildReference(t);
  initialized_ = true;
  prev_update_t_ = t;
}

// Preview control at its own period; the CoM in between from the cart's cubic. Sets the
// planned ZMP and CoM; returns the CoM.
Eigen::Vector2d WalkingController::previewCom(double t) {
  while (t + 1e-9 >= next_sample_t_) {
    for (int a = 0; a < 2; ++a) {
      for (int j = 0; j <= preview_.horizon(); ++j) ref_[a][j] = zmpAt(next_sample_t_ + j * preview_.options().dt)(a);
      cart_at_sample_[a] = cart_[a].x;
      jerk_[a] = preview_.update(&cart_[a], ref_[a].data());
    }
    sample_t_ = next_sample_t_;
    next_sample_t_ += preview_.options().dt;
  }
  zmp_planned_ = zmpAt(t);
  Eigen::Vector2d com;
  for (int a = 0; a < 2; ++a) com(a) = ZmpPreviewController::predict(cart_at_sample_[a], jerk_[a], t - sample_t_)(0);
  com_planned_ = com;
  return com;
}

// The soles now (the swing foot on its way, lifted), and the base's heading between them.
double WalkingController::soleTargets(double t, Eigen::Isometry3d sole[2]) const {
  for (int s = 0; s < 2; ++s) sole[s] = toPose3(foot_[s], 0.0);
  if (phase_ != Phase::kSingle) return foot_[0].yaw + 0.5 * wrapAngle(foot_[1].yaw - foot_[0].yaw);
  const ril_common::Footstep& st = steps_[step_];
  const int side = static_cast<int>(st.foot);
  const double s = std::clamp((t - phase_start_) / ssTime(step_), 0.0, 1.0);
  const double h = swingProgress(s);
  ril_common::Pose2 p = swingPose(h);
  p = compose(p, swingBulge(s));
  const double lift = options_.step_height * std::pow(std::sin(M_PI * s), 2);
  sole[side] = toPose3(p, lift);
  const ril_common::Pose2& stance = foot_[1 - side];
  return stance.yaw + 0.5 * wrapAngle(p.yaw - stance.yaw);
}

// The joints: the base at walking height (reached from the start posture in init_time),
// heading `yaw`, placed so that the whole-body CoM is on the reference; the legs by IK to the
// soles; arms and head to zero.
std::vector<double> WalkingController::legJoints(double t, double yaw, const Eigen::Isometry3d sole[2],
                                                 const Eigen::Vector2d& com) {
  const double height = init_height_ + (options_.base_height - init_height_) * smooth((t - init_start_) / options_.init_time);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<double> qd = q_des_;
  const double settled = smooth((t - init_start_) / options_.init_time);
  for (size_t j = 0; j < qd.size(); ++j)
    if (!leg_joint_[j]) qd[j] = init_q_[j] * (1.0 - settled);  // arms and head to zero
  Eigen::Vector2d base_xy = com - (base.linear() * comInBase(qd)).head<2>();
  LegIkResult ik[2];
  for (int iter = 0; iter < 3; ++iter) {
    base.translation() = Eigen::Vector3d(base_xy.x(), base_xy.y(), height);
    for (int s = 0; s < 2; ++s) {
      ik[s] = legs_[s].solve(base, sole[s]);
      for (int i = 0; i < 6; ++i) qd[legs_[s].jointIndices()[i]] = ik[s].q[i];
    }
    const Eigen::Vector2d c = (base * comInBase(qd)).head<2>();
    base_xy += com - c;
  }
  for (int s = 0; s < 2; ++s)
    if (ik[s].status != IkStatus::kExact) ++ik_failures_;
  return qd;
}

// The servos' targets from the desired joints `qd` (q_des_ still the previous ones).
void WalkingController::servoTargets(const std::vector<double>& qd, const std::vector<double>& q, double dt) {
  // Velocity feed-forward: target = q + qdot / gain (bounded).
  out_ = qd;
  if (dt > 0) {
    for (int s = 0; s < 2; ++s)
      for (int j : legs_[s].jointIndices())
        out_[j] += std::clamp((qd[j] - q_des_[j]) / dt, -6.0, 6.0) / options_.servo_gain;
  }
  // Integral of the leg joints' tracking errors: ODE's iterative solver leaves the loaded
  // joints (the stance hip roll above all) short of their targets; this makes up for it.
  if (options_.joint_integral_gain > 0 && dt > 0) {
    for (int s = 0; s < 2; ++s)
      for (int i = 0; i < 6; ++i) {
        const int j = legs_[s].jointIndices()[i];
        double& acc = joint_offset_[s][i];
        acc = std::clamp(acc + options_.joint_integral_gain * (q_des_[j] - q[j]) * dt, -0.1, 0.1);
        out_[j] += acc;
      }
  }
}

// Torso attitude into the stance ankles: a forward (backward) lean pitches the feet down
// (up) against it, a sideways one rolls them. In odom, where `yaw` is: in the world frame a
// robot placed heading west read a forward lean as a backward one and fell at its first steps.
void WalkingController::attitudeFeedback(const Eigen::Isometry3d& base, double yaw) {
  if (!(options_.attitude_gain > 0)) return;
  const Eigen::Matrix3d r = base.linear();
  const Eigen::Matrix3d rel = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r;
  const double pitch = std::atan2(rel(0, 2), rel(2, 2));  // > 0 leaning forward
  const double roll = std::atan2(-rel(1, 2), rel(2, 2));  // > 0 leaning to the right
  for (int s = 0; s < 2; ++s) {
    if (phase_ == Phase::kSingle && static_cast<int>(steps_[step_].foot) == s) continue;
    out_[legs_[s].jointIndices()[4]] += options_.attitude_gain * pitch;
    out_[legs_[s].jointIndices()[5]] += options_.attitude_gain * roll;
  }
}

// Torso heading: the swing foot is placed from the torso, so a torso turned away from its
// reference (the stance foot twisting on the ground, the swing leg's reaction) would set the
// foot down turned as much; its hip yaw turns the other way.
void WalkingController::headingFeedback(const Eigen::Isometry3d& base, double yaw) {
  if (!(options_.heading_gain > 0 && phase_ == Phase::kSingle)) return;
  const Eigen::Matrix3d r = base.linear();
  const double error = wrapAngle(std::atan2(r(1, 0), r(0, 0)) - yaw);
  out_[legs_[static_cast<int>(steps_[step_].foot)].jointIndices()[0]] += std::clamp(options_.heading_gain * error, -0.3, 0.3);
}

// Foot damping control on the stance foot in single support: its measured centre of
// pressure is pulled towards the planned ZMP by turning the ankle against the excess
// (toes up when the pressure is too far forward, the loaded edge up when it is too far out);
// the offsets leak away, and do so on the swing foot and in double support.
void WalkingController::footDamping(double dt) {
  if (!(options_.cop_gain > 0 && dt > 0)) return;
  for (int s = 0; s < 2; ++s) {
    double* off = ankle_offset_[s];
    off[0] -= off[0] * dt / 0.3;
    off[1] -= off[1] * dt / 0.3;
    const bool stance = phase_ == Phase::kSingle && static_cast<int>(steps_[step_].foot) != s;
    if (stance && foot_fz_[s] > options_.contact_force) {
      const Eigen::Isometry3d& sole = sole_in_odom_[s];
      const Eigen::Vector2d want =
          (sole.inverse() * Eigen::Vector3d(zmp_planned_.x(), zmp_planned_.y(), sole.translation().z())).head<2>();
      const Eigen::Vector2d e = foot_cop_[s] - want;
      off[0] = std::clamp(off[0] - options_.cop_gain * e.x() * dt, -0.1, 0.1);
      off[1] = std::clamp(off[1] + options_.cop_gain * e.y() * dt, -0.1, 0.1);
    }
    out_[legs_[s].jointIndices()[4]] += off[0];
    out_[legs_[s].jointIndices()[5]] += off[1];
  }
}

}  // namespace ode_humanoid_sim
