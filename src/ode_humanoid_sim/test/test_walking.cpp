// The walking controller in the ODE physics, through the Simulator, in sim time (seeded runs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "ode_humanoid_sim/footsteps.h"
#include "ode_humanoid_sim/walking_controller.h"
#include "test_util.h"

namespace ode_humanoid_sim {
namespace {

const StepLimits& stepLimits() {
  static const StepLimits limits = loadStepLimits(std::string(CONFIG_DIR) + "/step_limits.yaml");
  return limits;
}

double yawOf(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d x = t.linear().col(0);
  return std::atan2(x.y(), x.x());
}

Pose2 groundTruth(const Eigen::Isometry3d& t) { return {t.translation().x(), t.translation().y(), yawOf(t)}; }

// Footsteps that take the body (the point between the soles, its heading) from `body` through
// the waypoints: every step moves the body forward by at most `stride`; sideways moves and
// turns are made by the foot on that side (the other one closes up), by at most `side_step`
// and `turn`. Ends with the feet side by side.
std::vector<Footstep> planPath(Pose2 body, const std::vector<Pose2>& waypoints, double duration = 0.5,
                               double stride = 0.06, double side_step = 0.04, double turn = 0.3) {
  const double half = stepLimits().standing_separation / 2;
  std::vector<Footstep> steps;
  Foot next = Foot::kLeft;
  bool first = true;
  for (const Pose2& w : waypoints) {
    for (int guard = 0; guard < 2000; ++guard) {
      const Pose2 d = relative(body, w);
      const bool there = std::hypot(d.x, d.y) < 1e-4 && std::abs(d.yaw) < 1e-4;
      if (there) break;
      if (first) {  // lead with the foot on the side of the turn or the sideways move
        next = (std::abs(d.yaw) > 1e-4 ? d.yaw : d.y) >= 0 ? Foot::kLeft : Foot::kRight;
        first = false;
      }
      const double side = next == Foot::kLeft ? 1.0 : -1.0;
      Pose2 inc;
      inc.x = std::clamp(d.x, -0.7 * stepLimits().max_backward, stride);
      if (d.y * side > 0) inc.y = std::clamp(d.y, -side_step, side_step);
      if (d.yaw * side > 0) inc.yaw = std::clamp(d.yaw, -turn, turn);
      body = compose(body, inc);
      steps.push_back({next, compose(body, {0, side * half, 0}), duration});
      next = other(next);
    }
  }
  // The last foot to move closes up beside the other one.
  if (!steps.empty()) {
    const double side = next == Foot::kLeft ? 1.0 : -1.0;
    steps.push_back({next, compose(body, {0, side * half, 0}), duration});
  }
  return steps;
}

struct TouchdownErrors {
  std::vector<double> pos, yaw;      // measured (odom) against commanded
  std::vector<double> gt_pos, gt_yaw;  // ground truth: step relative to the stance foot vs commanded
  double median(std::vector<double> v) const {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }
  double max(const std::vector<double>& v) const { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }
};

class Walking : public ::testing::Test {
 protected:
  Walking() : sim(humanoid(), {}, SimulatorOptions()), ctl(humanoid(), stepLimits()) {}

  // Runs the controller for at most `seconds` of sim time or until done() holds.
  void run(double seconds, const std::function<bool()>& done = nullptr) {
    const int64_t end = sim.timeNs() + static_cast<int64_t>(seconds * 1e9);
    const int sole[2] = {humanoid().linkIndex("l_sole"), humanoid().linkIndex("r_sole")};
    while (sim.timeNs() < end) {
      ctl.update(sim, &q);
      sim.setTargets(q);
      sim.step();
      max_tilt = std::max(max_tilt, std::acos(std::clamp(sim.linkInWorld(humanoid().root()).linear()(2, 2), -1.0, 1.0)));
      // Ground truth at touch-down: the new sole against the stance sole, when measured.
      while (seen < ctl.executedSteps().size()) {
        const ExecutedStep& e = ctl.executedSteps()[seen++];
        const int side = static_cast<int>(e.commanded.foot);
        const Pose2 moved = groundTruth(sim.linkInWorld(sole[side]));
        const Pose2 stance = groundTruth(sim.linkInWorld(sole[1 - side]));
        const Pose2 actual = relative(stance, moved);
        const Pose2 wanted = relative(stance_cmd[1 - side], e.commanded.target);
        err.pos.push_back(std::hypot(e.measured.x - e.commanded.target.x, e.measured.y - e.commanded.target.y));
        err.yaw.push_back(std::abs(wrapAngle(e.measured.yaw - e.commanded.target.yaw)));
        err.gt_pos.push_back(std::hypot(actual.x - wanted.x, actual.y - wanted.y));
        err.gt_yaw.push_back(std::abs(wrapAngle(actual.yaw - wanted.yaw)));
        stance_cmd[side] = e.commanded.target;
      }
      if (ctl.state() == WalkingState::kFallen) return;
      if (done && done()) return;
    }
  }

  void stand() {
    run(1.5);
    ASSERT_EQ(ctl.state(), WalkingState::kStanding);
    stance_cmd[0] = ctl.footReference(Foot::kLeft);
    stance_cmd[1] = ctl.footReference(Foot::kRight);
  }

  Pose2 body() const {
    const Pose2 l = ctl.footReference(Foot::kLeft), r = ctl.footReference(Foot::kRight);
    return {0.5 * (l.x + r.x), 0.5 * (l.y + r.y), l.yaw + 0.5 * wrapAngle(r.yaw - l.yaw)};
  }

  // Walks a plan to its end; returns the sim time it took.
  double walk(const std::vector<Footstep>& steps, double timeout) {
    const double t0 = sim.timeNs() * 1e-9;
    const PlanStatus s = ctl.setPlan({steps});
    EXPECT_TRUE(s.accepted) << s.message;
    run(timeout, [&] { return ctl.state() == WalkingState::kStanding; });
    EXPECT_EQ(ctl.state(), WalkingState::kStanding) << ctl.fallReason();
    return sim.timeNs() * 1e-9 - t0;
  }

  void expectAccurate(const char* what) {
    std::printf("[ figures  ] %s: %zu steps; touch-down (odom) median %.4f m %.3f deg, max %.4f m %.3f deg;"
                " ground truth vs stance median %.4f m %.3f deg, max %.4f m %.3f deg; max tilt %.3f rad\n",
                what, err.pos.size(), err.median(err.pos), err.median(err.yaw) * 180 / M_PI, err.max(err.pos),
                err.max(err.yaw) * 180 / M_PI, err.median(err.gt_pos), err.median(err.gt_yaw) * 180 / M_PI,
                err.max(err.gt_pos), err.max(err.gt_yaw) * 180 / M_PI, max_tilt);
    EXPECT_LE(err.median(err.pos), 0.01);
    EXPECT_LE(err.median(err.yaw), 2 * M_PI / 180);
    EXPECT_LE(err.max(err.pos), 0.03);
    EXPECT_LE(err.max(err.yaw), 5 * M_PI / 180);
    EXPECT_LE(err.median(err.gt_pos), 0.01);
    EXPECT_LE(err.median(err.gt_yaw), 2 * M_PI / 180);
    EXPECT_LE(err.max(err.gt_pos), 0.03);
    EXPECT_LE(err.max(err.gt_yaw), 5 * M_PI / 180);
  }

  Simulator sim;
  WalkingController ctl;
  std::vector<double> q;
  size_t seen = 0;
  Pose2 stance_cmd[2];
  TouchdownErrors err;
  double max_tilt = 0;
};

TEST_F(Walking, StandsAtWalkingHeight) {
  stand();
  run(2.0);
  EXPECT_EQ(ctl.state(), WalkingState::kStanding);
  const Eigen::Isometry3d base = sim.linkInWorld(humanoid().root());
  EXPECT_NEAR(base.translation().z(), ctl.options().base_height, 0.005);
  EXPECT_LT(max_tilt, 0.02);
  // Standing still, the measured ZMP is where the reference is.
  EXPECT_LT((ctl.measuredZmp() - ctl.plannedZmp()).norm(), 0.01)
      << ctl.measuredZmp().transpose() << " vs " << ctl.plannedZmp().transpose();
}

TEST_F(Walking, StepsInPlace) {
  stand();
  std::vector<Footstep> steps;
  for (int i = 0; i < 8; ++i) {
    const Foot f = i % 2 ? Foot::kRight : Foot::kLeft;
    steps.push_back({f, ctl.footReference(f), 0.5});
  }
  walk(steps, 10);
  expectAccurate("in place");
  EXPECT_EQ(ctl.executedSteps().size(), 8u);
}

TEST_F(Walking, WalksTwoMetresStraight) {
  stand();
  const std::vector<Footstep> steps = planPath(body(), {{2.0, 0, 0}});
  const double t = walk(steps, 60);
  const Eigen::Vector3d base = sim.linkInWorld(humanoid().root()).translation();
  std::printf("[ figures  ] 2 m: %.3f m in %.2f s, %zu steps\n", base.x(), t, steps.size());
  EXPECT_NEAR(base.x(), 2.0, 0.1);
  expectAccurate("2 m straight");
}

}  // namespace
}  // namespace ode_humanoid_sim
