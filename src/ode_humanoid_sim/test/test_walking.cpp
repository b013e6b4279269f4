// The walking controller in the ODE physics, through the Simulator, in sim time (seeded runs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>

#include "ril_common/footsteps.h"
#include "ode_humanoid_sim/simulator.h"
#include "ode_humanoid_sim/walking_controller.h"
#include "step_paths.h"
#include "test_util.h"

namespace ode_humanoid_sim {
namespace {

const ril_common::StepLimits& stepLimits() {
  static const ril_common::StepLimits limits = ril_common::loadStepLimits(std::string(CONFIG_DIR) + "/step_limits.yaml");
  return limits;
}

double yawOf(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d x = t.linear().col(0);
  return std::atan2(x.y(), x.x());
}

ril_common::Pose2 groundTruth(const Eigen::Isometry3d& t) { return {t.translation().x(), t.translation().y(), yawOf(t)}; }

std::vector<ril_common::Footstep> planPath(ril_common::Pose2 body, const std::vector<ril_common::Pose2>& waypoints, double duration = 0.5,
                               double stride = 0.06, double side_step = 0.04, double turn = 0.3,
                               int first_foot = -1) {
  return ode_humanoid_sim::planPath(stepLimits(), body, waypoints, duration, stride, side_step, turn, first_foot);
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
  explicit Walking(std::vector<WorldBox> statics = {}, SimulatorOptions options = {})
      : sim(humanoid(), std::move(statics), std::move(options)), ctl(humanoid(), stepLimits()) {}

  // Runs the controller for at most `seconds` of sim time or until done() holds.
  void run(double seconds, const std::function<bool()>& done = nullptr) {
    const int64_t end = sim.timeNs() + static_cast<int64_t>(seconds * 1e9);
    const int sole[2] = {humanoid().linkIndex("l_sole"), humanoid().linkIndex("r_sole")};
    while (sim.timeNs() < end) {
      ctl.update(sim.walkingSensors(), &q);
      sim.setTargets(q);
      sim.step();
      max_tilt = std::max(max_tilt, std::acos(std::clamp(sim.linkInWorld(humanoid().root()).linear()(2, 2), -1.0, 1.0)));
      if (ctl.state() == WalkingState::kWalking && std::isfinite(ctl.measuredZmp().x())) {
        const double e = (ctl.measuredZmp() - ctl.plannedZmp()).norm();
        zmp_sq += e * e;
        ++zmp_n;
      }
      // Ground truth at touch-down: the new sole against the stance sole, when measured.
      while (seen < ctl.executedSteps().size()) {
        const ExecutedStep& e = ctl.executedSteps()[seen++];
        const int side = static_cast<int>(e.commanded.foot);
        const ril_common::Pose2 moved = groundTruth(sim.linkInWorld(sole[side]));
        const ril_common::Pose2 stance = groundTruth(sim.linkInWorld(sole[1 - side]));
        const ril_common::Pose2 actual = relative(stance, moved);
        const ril_common::Pose2 wanted = relative(stance_cmd[1 - side], e.commanded.target);
        err.pos.push_back(std::hypot(e.measured.x - e.commanded.target.x, e.measured.y - e.commanded.target.y));
        err.yaw.push_back(std::abs(ril_common::wrapAngle(e.measured.yaw - e.commanded.target.yaw)));
        err.gt_pos.push_back(std::hypot(actual.x - wanted.x, actual.y - wanted.y));
        err.gt_yaw.push_back(std::abs(ril_common::wrapAngle(actual.yaw - wanted.yaw)));
        stance_cmd[side] = e.commanded.target;
      }
      // The simulator's kinematic odometry against ground truth, in the odom frame it started in.
      if (!odom_started) {
        world_to_odom = sim.linkInWorld(humanoid().root()) * sim.baseInOdom().inverse();
        odom_started = true;
      }
      const Eigen::Vector3d truth_in_odom = world_to_odom.inverse() * sim.linkInWorld(humanoid().root()).translation();
      odom_error = (sim.baseInOdom().translation() - truth_in_odom).head<2>().norm();
      if (trace && sim.timeNs() % 20000000 == 0) {
        const Eigen::Isometry3d b = sim.linkInWorld(humanoid().root());
        std::printf("t %.2f %s %s step %d base %.3f %.3f %.3f yaw %.3f tilt %.3f com %.3f %.3f zmp %.3f %.3f meas %.3f %.3f F %.0f %.0f\n",
                    sim.timeNs() * 1e-9, toString(ctl.state()), toString(ctl.supportPhase()), ctl.currentStep(),
                    b.translation().x(), b.translation().y(), b.translation().z(), yawOf(b),
                    std::acos(std::clamp(b.linear()(2, 2), -1.0, 1.0)), ctl.plannedCom().x(), ctl.plannedCom().y(),
                    ctl.plannedZmp().x(), ctl.plannedZmp().y(), ctl.measuredZmp().x(), ctl.measuredZmp().y(),
                    sim.soleForce(0), sim.soleForce(1));
        const ril_common::Pose2 gl = groundTruth(sim.linkInWorld(sole[0])), gr = groundTruth(sim.linkInWorld(sole[1]));
        const ril_common::Pose2 rl = ctl.footReference(ril_common::Foot::kLeft), rr = ctl.footReference(ril_common::Foot::kRight);
        std::printf("   soles L %.3f %.3f %.3f (ref %.3f %.3f %.3f) R %.3f %.3f %.3f (ref %.3f %.3f %.3f) z %.3f %.3f\n", gl.x, gl.y,
                    gl.yaw, rl.x, rl.y, rl.yaw, gr.x, gr.y, gr.yaw, rr.x, rr.y, rr.yaw,
                    sim.linkInWorld(sole[0]).translation().z(), sim.linkInWorld(sole[1]).translation().z());
      }
      if (ctl.state() == WalkingState::kFallen) return;
      if (done && done()) return;
    }
  }

  // Stands up to walking height while the state estimator calibrates (the robot must stand).
  void stand() {
    run(60, [&] { return sim.timeNs() >= 1500000000 && ctl.ready(); });
    ASSERT_EQ(ctl.state(), WalkingState::kStanding);
    stance_cmd[0] = ctl.footReference(ril_common::Foot::kLeft);
    stance_cmd[1] = ctl.footReference(ril_common::Foot::kRight);
  }

  ril_common::Pose2 body() const {
    const ril_common::Pose2 l = ctl.footReference(ril_common::Foot::kLeft), r = ctl.footReference(ril_common::Foot::kRight);
    return {0.5 * (l.x + r.x), 0.5 * (l.y + r.y), l.yaw + 0.5 * ril_common::wrapAngle(r.yaw - l.yaw)};
  }

  // Walks a plan to its end; returns the sim time it took.
  double walk(const std::vector<ril_common::Footstep>& steps, double timeout) {
    const double t0 = sim.timeNs() * 1e-9;
    const PlanStatus s = ctl.setPlan({steps});
    EXPECT_TRUE(s.accepted) << s.message;
    run(timeout, [&] { return ctl.state() == WalkingState::kStanding; });
    EXPECT_EQ(ctl.state(), WalkingState::kStanding) << ctl.fallReason();
    return sim.timeNs() * 1e-9 - t0;
  }

  void expectAccurate(const char* what) {
    std::printf("[ figures  ] %s: %zu steps; touch-down (odom) median %.4f m %.3f deg, max %.4f m %.3f deg;"
                " ground truth vs stance median %.4f m %.3f deg, max %.4f m %.3f deg; max tilt %.3f rad; ZMP rms error %.4f m; inexact IK %d\n",
                what, err.pos.size(), err.median(err.pos), err.median(err.yaw) * 180 / M_PI, err.max(err.pos),
                err.max(err.yaw) * 180 / M_PI, err.median(err.gt_pos), err.median(err.gt_yaw) * 180 / M_PI,
                err.max(err.gt_pos), err.max(err.gt_yaw) * 180 / M_PI, max_tilt, std::sqrt(zmp_sq / std::max(zmp_n, 1)),
                ctl.ikFailures());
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
  ril_common::Pose2 stance_cmd[2];
  TouchdownErrors err;
  double max_tilt = 0;
  double zmp_sq = 0;  // measured against planned ZMP while walking
  int zmp_n = 0;
  const bool trace = std::getenv("WALK_TRACE") != nullptr;  // a line every 20 ms of sim time
  bool odom_started = false;
  Eigen::Isometry3d world_to_odom = Eigen::Isometry3d::Identity();
  double odom_error = 0;  // m, the simulator's odometry from ground truth, now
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
  std::vector<ril_common::Footstep> steps;
  for (int i = 0; i < 8; ++i) {
    const ril_common::Foot f = i % 2 ? ril_common::Foot::kRight : ril_common::Foot::kLeft;
    steps.push_back({f, ctl.footReference(f), 0.5});
  }
  walk(steps, 10);
  expectAccurate("in place");
  EXPECT_EQ(ctl.executedSteps().size(), 8u);
}

double baseYaw(const Simulator& sim) { return yawOf(sim.linkInWorld(humanoid().root())); }
Eigen::Vector3d basePosition(const Simulator& sim) { return sim.linkInWorld(humanoid().root()).translation(); }

TEST_F(Walking, WalksTenMetresStraight) {
  stand();
  const std::vector<ril_common::Footstep> steps = planPath(body(), {{10.0, 0, 0}});
  const double t = walk(steps, 120);
  const Eigen::Vector3d base = basePosition(sim), estimate = sim.baseInOdom().translation();
  std::printf("[ figures  ] 10 m: base at x %.3f y %.3f m (its estimate: %.3f %.3f) after %.1f s sim, %zu steps of %.2f s: %.3f m/s\n",
              base.x(), base.y(), estimate.x(), estimate.y(), t, steps.size(), steps[0].duration, base.x() / t);
  // The controller walks on the state estimate: there the walk ends where planned, within
  // 5 cm (the bar the ground truth met while the controller walked on it, before issue 18).
  // The truth is off from it by the estimate's drift: within issue 18's target, 3 % of the
  // distance walked (a tenth of a degree of heading is 2 cm at the end of 10 m).
  EXPECT_NEAR(estimate.x(), 10.0, 0.05);
  EXPECT_NEAR(estimate.y(), 0.0, 0.05);
  EXPECT_EQ(ctl.executedSteps().size(), steps.size());
  expectAccurate("10 m straight");
  std::printf("[ figures  ] 10 m: the robot's estimate %.3f m from ground truth\n", odom_error);
  EXPECT_LT(odom_error, 0.3);
  EXPECT_NEAR(base.x(), 10.0, 0.3);
  EXPECT_NEAR(base.y(), 0.0, 0.3);
}

// The fastest straight walk the limits allow: the longest stride at the shortest duration
// max_foot_speed leaves for it.
TEST_F(Walking, WalksAtTheLimits) {
  stand();
  const double stride = stepLimits().max_forward - 1e-6;
  const double duration = 2 * stride / stepLimits().max_foot_speed + 1e-3;
  const ril_common::Pose2 b = body();
  const std::vector<ril_common::Footstep> steps = planPath(b, {compose(b, {2.0, 0, 0})}, duration, stride);
  const double t = walk(steps, 60);
  const Eigen::Vector3d base = basePosition(sim);
  std::printf("[ figures  ] at the limits: stride %.3f m, %.3f s steps: %.3f m in %.1f s, %.3f m/s walking\n", stride,
              duration, base.x() - b.x, t, stride / duration);
  EXPECT_NEAR(base.x(), b.x + 2.0 + 0.016, 0.03);
  expectAccurate("at the limits");
}

// Sideways steps and turns at their limits, at the shortest step duration.
TEST_F(Walking, StepsSidewaysAndTurnsAtTheLimits) {
  stand();
  const double d = stepLimits().min_duration;
  const ril_common::Pose2 b = body();
  const ril_common::Pose2 aside = compose(b, {0, 0.3, 0});
  std::vector<ril_common::Footstep> steps =
      planPath(b, {aside, compose(aside, {0, 0, M_PI / 2})}, d, 0.06, stepLimits().max_lateral - 1e-6,
               stepLimits().max_yaw - 1e-6);
  walk(steps, 60);
  const Eigen::Vector3d base = basePosition(sim);
  std::printf("[ figures  ] sideways and turning at the limits (%.2f s steps): base at x %.3f y %.3f heading %.1f deg\n",
              d, base.x(), base.y(), baseYaw(sim) * 180 / M_PI);
  EXPECT_NEAR(base.y(), aside.y, 0.03);
  EXPECT_LT(std::abs(ril_common::wrapAngle(baseYaw(sim) - M_PI / 2)), 3 * M_PI / 180);
  expectAccurate("sideways and turning at the limits");
}

class TurnInPlace : public Walking, public ::testing::WithParamInterface<double> {};

TEST_P(TurnInPlace, EndsOnTheNewHeading) {
  stand();
  const double angle = GetParam() * M_PI / 180;
  const ril_common::Pose2 b = body();
  walk(planPath(b, {{b.x, b.y, b.yaw + angle}}), 60);
  std::printf("[ figures  ] turn %+.0f deg: heading %+.2f deg, base moved %.3f m, %zu steps\n", GetParam(),
              baseYaw(sim) * 180 / M_PI, basePosition(sim).head<2>().norm(), ctl.executedSteps().size());
  EXPECT_LT(std::abs(ril_common::wrapAngle(baseYaw(sim) - (b.yaw + angle))), 3 * M_PI / 180);
  EXPECT_LT((basePosition(sim).head<2>() - Eigen::Vector2d(b.x, b.y)).norm(), 0.05);
  expectAccurate("turn in place");
}

INSTANTIATE_TEST_SUITE_P(Walking, TurnInPlace, ::testing::Values(90.0, -90.0, 180.0));

TEST_F(Walking, WalksSidewaysHalfAMetre) {
  stand();
  const ril_common::Pose2 b = body();
  walk(planPath(b, {compose(b, {0, 0.5, 0})}), 60);
  const Eigen::Vector3d base = basePosition(sim);
  std::printf("[ figures  ] sideways: base at x %.3f y %.3f m, %zu steps\n", base.x(), base.y(),
              ctl.executedSteps().size());
  EXPECT_NEAR(base.y(), 0.5, 0.03);
  EXPECT_NEAR(base.x(), b.x, 0.03);
  expectAccurate("sideways 0.5 m");
}

TEST_F(Walking, WalksATwoMetreSquareTurningAtTheCorners) {
  stand();
  const ril_common::Pose2 b = body();
  std::vector<ril_common::Pose2> corners;
  ril_common::Pose2 p = b;
  for (int side = 0; side < 4; ++side) {
    p = compose(p, {2.0, 0, 0});
    corners.push_back(p);
    p = compose(p, {0, 0, M_PI / 2});
    corners.push_back(p);
  }
  const std::vector<ril_common::Footstep> steps = planPath(b, corners);
  const double t = walk(steps, 200);
  const Eigen::Vector3d base = basePosition(sim);
  std::printf("[ figures  ] square: back at x %.3f y %.3f m heading %.2f deg after %.1f s, %zu steps\n",
              base.x() - b.x, base.y() - b.y, baseYaw(sim) * 180 / M_PI, t, steps.size());
  EXPECT_LT((base.head<2>() - Eigen::Vector2d(b.x, b.y)).norm(), 0.05);
  EXPECT_LT(std::abs(ril_common::wrapAngle(baseYaw(sim) - b.yaw)), 3 * M_PI / 180);
  expectAccurate("square");
}

// Three posts 1 m apart along y = 0.22, in the physics.
std::vector<WorldBox> threePosts() {
  std::vector<WorldBox> posts;
  for (int i = 0; i < 3; ++i) {
    WorldBox post;
    post.name = "post" + std::to_string(i);
    post.pose.translation() = Eigen::Vector3d(i + 1.0, 0.22, 0.25);
    post.size = Eigen::Vector3d(0.04, 0.04, 0.5);
    posts.push_back(post);
  }
  return posts;
}

class Slalom : public Walking {
 protected:
  Slalom() : Walking(threePosts()) {}
};

TEST_F(Slalom, WeavesBetweenThreePosts) {
  stand();
  // y = a - a cos(pi x), a = 0.22: 0.44 at x = 1, 0 at 2, 0.44 at 3 (left, right, left of the
  // posts), level at the start and the end (x = 4), the heading along it.
  const double a = 0.22;
  std::vector<ril_common::Pose2> path;
  for (double x = 0.1; x <= 4.0 + 1e-9; x += 0.1)
    path.push_back({x, a - a * std::cos(M_PI * x), std::atan(a * M_PI * std::sin(M_PI * x))});
  const std::vector<ril_common::Footstep> steps = planPath(body(), path);
  if (trace)
    for (const ril_common::Footstep& f : steps) std::printf("step %s %.3f %.3f %.3f\n", toString(f.foot), f.target.x, f.target.y, f.target.yaw);
  const PlanStatus s = ctl.setPlan({steps});
  ASSERT_TRUE(s.accepted) << s.message;
  double nearest = 1e9, side[3] = {0, 0, 0};
  run(150, [&] {
    const Eigen::Vector3d b = basePosition(sim);
    for (int i = 0; i < 3; ++i) {
      nearest = std::min(nearest, (b.head<2>() - Eigen::Vector2d(i + 1.0, a)).norm());
      if (std::abs(b.x() - (i + 1.0)) < 0.02) side[i] = b.y() - a;
    }
    return ctl.state() == WalkingState::kStanding;
  });
  std::printf("[ figures  ] slalom: %zu steps, base passed the posts at y %+.3f %+.3f %+.3f m, nearest %.3f m; "
              "end x %.3f y %.3f\n",
              steps.size(), side[0], side[1], side[2], nearest, basePosition(sim).x(), basePosition(sim).y());
  EXPECT_EQ(ctl.state(), WalkingState::kStanding) << ctl.fallReason();
  // Passed left, right, left; never nearer than the shoulders' half width plus the post's.
  EXPECT_GT(side[0], 0.15);
  EXPECT_LT(side[1], -0.15);
  EXPECT_GT(side[2], 0.15);
  EXPECT_GT(nearest, 0.13 + 0.02);
  EXPECT_NEAR(basePosition(sim).x(), 4.0, 0.05);
  EXPECT_NEAR(basePosition(sim).y(), 0.0, 0.05);
  expectAccurate("slalom");
}

TEST_F(Walking, TwoHundredStepsWithoutAFall) {
  stand();
  // Out and back twice along 2.5 m, turning round at the ends.
  ril_common::Pose2 b = body();
  std::vector<ril_common::Pose2> legs;
  std::vector<ril_common::Footstep> steps;
  while (steps.size() < 200) {
    b = compose(b, {2.5, 0, 0});
    legs.push_back(b);
    b = compose(b, {0, 0, M_PI});
    legs.push_back(b);
    steps = planPath(body(), legs);
  }
  const double t = walk(steps, 300);
  std::printf("[ figures  ] %zu steps in %.1f s without a fall (max tilt %.3f rad)\n", ctl.executedSteps().size(), t,
              max_tilt);
  EXPECT_GE(ctl.executedSteps().size(), 200u);
  expectAccurate("200 steps");
}

TEST_F(Walking, RefusesAnInfeasibleStepAndKeepsStanding) {
  stand();
  const ril_common::Pose2 l = ctl.footReference(ril_common::Foot::kLeft), r = ctl.footReference(ril_common::Foot::kRight);
  const std::vector<ril_common::Footstep> steps = {{ril_common::Foot::kLeft, compose(l, {0.05, 0, 0}), 0.5},
                                       {ril_common::Foot::kRight, compose(r, {0.10, 0, 0}), 0.5},
                                       {ril_common::Foot::kLeft, compose(l, {0.25, 0, 0}), 0.5}};  // 0.15 ahead
  const PlanStatus s = ctl.setPlan({steps});
  EXPECT_FALSE(s.accepted);
  EXPECT_EQ(s.step, 2);
  EXPECT_EQ(s.limit, "max_forward");
  EXPECT_EQ(s.message, "step 2 (left foot): forward step 0.150 m breaks max_forward 0.080 m");
  run(2.0);
  EXPECT_EQ(ctl.state(), WalkingState::kStanding);
  EXPECT_TRUE(ctl.executedSteps().empty());
  const Eigen::Vector3d sole = sim.linkInWorld(humanoid().linkIndex("l_sole")).translation();
  EXPECT_LT((sole.head<2>() - Eigen::Vector2d(l.x, l.y)).norm(), 0.002);
  EXPECT_LT(max_tilt, 0.02);
}

TEST_F(Walking, TakesOverAReplacedPlanAtTheNextStepBoundary) {
  stand();
  const ril_common::Pose2 b = body();
  const std::vector<ril_common::Footstep> straight = planPath(b, {compose(b, {2.0, 0, 0})});
  ASSERT_TRUE(ctl.setPlan({straight}).accepted);
  run(30, [&] { return ctl.executedSteps().size() >= 8; });
  ASSERT_EQ(ctl.state(), WalkingState::kWalking);
  const int current = ctl.currentStep(), next = ctl.nextStepIndex();
  ASSERT_EQ(next, current + 1);
  // A started step cannot be replaced.
  const PlanStatus late = ctl.replacePlan(current, {});
  EXPECT_FALSE(late.accepted);
  EXPECT_NE(late.message.find("has started already"), std::string::npos) << late.message;
  // From the next step on: veer off to the left by 45 degrees, 1 m.
  ril_common::Pose2 feet[2] = {ctl.footReference(ril_common::Foot::kLeft), ctl.footReference(ril_common::Foot::kRight)};
  for (int j = current; j < next; ++j) feet[static_cast<int>(straight[j].foot)] = straight[j].target;
  const ril_common::Pose2 from = {0.5 * (feet[0].x + feet[1].x), 0.5 * (feet[0].y + feet[1].y), 0};
  const ril_common::Pose2 goal = {from.x + 0.7, from.y + 0.7, M_PI / 4};
  const std::vector<ril_common::Footstep> veer =
      planPath(from, {{from.x, from.y, M_PI / 4}, goal}, 0.5, 0.06, 0.04, 0.3,
               static_cast<int>(other(straight[current].foot)));
  const PlanStatus s = ctl.replacePlan(next, veer);
  ASSERT_TRUE(s.accepted) << s.message;
  run(60, [&] { return ctl.state() == WalkingState::kStanding; });
  ASSERT_EQ(ctl.state(), WalkingState::kStanding) << ctl.fallReason();
  const auto& done = ctl.executedSteps();
  ASSERT_EQ(done.size(), static_cast<size_t>(next) + veer.size());
  EXPECT_EQ(done[current].commanded.target.x, straight[current].target.x);  // the old step ran out
  for (size_t k = 0; k < veer.size(); ++k) {
    EXPECT_EQ(done[next + k].index, static_cast<int>(next + k));
    EXPECT_EQ(done[next + k].commanded.target.x, veer[k].target.x);
  }
  const Eigen::Vector3d base = basePosition(sim);
  std::printf("[ figures  ] replaced at step %d: ended at x %.3f y %.3f heading %.1f deg\n", next, base.x(), base.y(),
              baseYaw(sim) * 180 / M_PI);
  EXPECT_NEAR(base.x(), goal.x, 0.05);
  EXPECT_NEAR(base.y(), goal.y, 0.05);
  expectAccurate("replaced plan");
}

TEST_F(Walking, StopsOnRequestWithTheFeetTogether) {
  stand();
  const ril_common::Pose2 b = body();
  ASSERT_TRUE(ctl.setPlan({planPath(b, {compose(b, {2.0, 0, 0})})}).accepted);
  run(30, [&] { return ctl.executedSteps().size() >= 5; });
  const int current = ctl.currentStep();
  ctl.requestStop();
  EXPECT_EQ(ctl.state(), WalkingState::kStopping);
  run(10, [&] { return ctl.state() == WalkingState::kStanding; });
  ASSERT_EQ(ctl.state(), WalkingState::kStanding) << ctl.fallReason();
  // The current step, then one to close up.
  EXPECT_EQ(ctl.executedSteps().size(), static_cast<size_t>(current) + 2);
  const ril_common::Pose2 l = groundTruth(sim.linkInWorld(humanoid().linkIndex("l_sole")));
  const ril_common::Pose2 r = groundTruth(sim.linkInWorld(humanoid().linkIndex("r_sole")));
  const ril_common::Pose2 d = relative(r, l);
  EXPECT_NEAR(d.x, 0.0, 0.01);
  EXPECT_NEAR(d.y, stepLimits().standing_separation, 0.01);
  EXPECT_NEAR(d.yaw, 0.0, 0.02);
  expectAccurate("stop");
}

TEST_F(Walking, ReportsAFallWithItsReason) {
  stand();
  // A hard shove at the chest, backwards: more than the ankles can hold.
  const dBodyID base = sim.robot().bodyOf(humanoid().root());
  for (int i = 0; i < 100 && ctl.state() != WalkingState::kFallen; ++i) {
    dBodyAddForce(base, -60.0, 0, 0);
    run(0.001);
  }
  run(3.0);
  ASSERT_EQ(ctl.state(), WalkingState::kFallen);
  EXPECT_NE(ctl.fallReason().find("torso tilt"), std::string::npos) << ctl.fallReason();
  // Fallen, it takes no plan.
  const PlanStatus s = ctl.setPlan({{{ril_common::Foot::kLeft, ctl.footReference(ril_common::Foot::kLeft), 0.5}}});
  EXPECT_FALSE(s.accepted);
  EXPECT_NE(s.message.find("fallen"), std::string::npos);
  EXPECT_TRUE(s.ready) << "fallen is an answer, not a reason to try again";
}

// Before its first control step the controller knows no feet: it takes no plan and says it is
// not ready (a planner tries again), not that the plan is wrong.
TEST(WalkingStart, TakesNoPlanBeforeItsFirstUpdateAndSaysItIsNotReady) {
  WalkingController c(humanoid(), stepLimits(), WalkingOptions());
  const PlanStatus s = c.setPlan({{{ril_common::Foot::kLeft, {0.05, 0.05, 0}, 0.5}}});
  EXPECT_FALSE(s.accepted);
  EXPECT_FALSE(s.ready);
  EXPECT_FALSE(c.replacePlan(0, {}).ready);
}

TEST(WalkingOptionsCheck, RefusesBadOptionsNamingThem) {
  WalkingOptions o;
  o.double_support_ratio = 1.5;
  try {
    WalkingController c(humanoid(), stepLimits(), o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("double_support_ratio"), std::string::npos) << e.what();
  }
  o = WalkingOptions();
  o.base_height = 0.30;  // above the stretched legs
  EXPECT_THROW(WalkingController(humanoid(), stepLimits(), o), std::invalid_argument);
}

// The controller knows only what it is given: the feet where the base estimate and the
// encoders put them (not where the robot is), and a fall from the estimate's tilt.
TEST(WalkingSensing, FeetComeFromTheBaseEstimateThroughTheLegs) {
  WalkingController ctl(humanoid(), stepLimits());
  WalkingSensors s;
  s.q.assign(humanoid().joints().size(), 0.0);
  const auto poses = humanoid().forwardKinematics(s.q);
  const int sole[2] = {humanoid().linkIndex("l_sole"), humanoid().linkIndex("r_sole")};
  s.base_in_odom = Eigen::Translation3d(1.0, 2.0, -poses[sole[0]].translation().z()) *
                   Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  for (FootWrench& w : s.foot) w.force.z() = 0.5 * humanoid().totalMass() * 9.81;
  std::vector<double> q;
  ctl.update(s, &q);
  ASSERT_EQ(q.size(), humanoid().joints().size());
  for (int side = 0; side < 2; ++side) {
    const Eigen::Isometry3d want = s.base_in_odom * poses[sole[side]];
    const ril_common::Pose2 got = ctl.footReference(side == 0 ? ril_common::Foot::kLeft : ril_common::Foot::kRight);
    EXPECT_NEAR(got.x, want.translation().x(), 1e-9);
    EXPECT_NEAR(got.y, want.translation().y(), 1e-9);
    EXPECT_NEAR(got.yaw, 0.3, 1e-9);
  }
  EXPECT_EQ(ctl.state(), WalkingState::kStanding);
  // Tilted by more than max_tilt in the estimate: fallen, whatever the rest says.
  s.t = 0.001;
  s.base_in_odom.rotate(Eigen::AngleAxisd(ctl.options().max_tilt + 0.05, Eigen::Vector3d::UnitX()));
  ctl.update(s, &q);
  EXPECT_EQ(ctl.state(), WalkingState::kFallen);
  EXPECT_NE(ctl.fallReason().find("tilt"), std::string::npos) << ctl.fallReason();
}

// The same inputs give the same walk, to the bit (the simulator is seeded, the controller has
// no randomness).
TEST(WalkingDeterminism, SameInputsGiveBitIdenticalWalks) {
  const auto walk = [] {
    Simulator sim(humanoid(), {}, SimulatorOptions());
    WalkingController ctl(humanoid(), stepLimits());
    std::vector<double> q;
    for (int i = 0, planned = 0; i < 8000; ++i) {
      if (!planned && ctl.ready()) {
        planned = 1;
        const ril_common::Pose2 l = ctl.footReference(ril_common::Foot::kLeft), r = ctl.footReference(ril_common::Foot::kRight);
        ctl.setPlan({{{ril_common::Foot::kLeft, compose(l, {0.05, 0, 0}), 0.5}, {ril_common::Foot::kRight, compose(r, {0.05, 0, 0}), 0.5}}});
      }
      ctl.update(sim.walkingSensors(), &q);
      sim.setTargets(q);
      sim.step();
    }
    std::vector<double> out = sim.robot().positions();
    for (const ExecutedStep& e : ctl.executedSteps()) out.insert(out.end(), {e.measured.x, e.measured.y, e.measured.yaw});
    return out;
  };
  const std::vector<double> a = walk(), b = walk();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), humanoid().joints().size());  // the steps were made
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
}

// Put down elsewhere: the simulator's odom starts anew under the robot, and so do the plans.
TEST_F(Walking, WalksInTheOdomFrameAfterBeingPlacedAnew) {
  EXPECT_FALSE(ctl.setPlan({{{ril_common::Foot::kLeft, {0, 0.05, 0}, 0.5}}}).accepted);  // no update yet
  sim.place(1.0, -0.5, M_PI / 2);
  ctl.reset();
  stand();
  const ril_common::Pose2 b = body();
  EXPECT_NEAR(b.x, 0.0, 0.03);
  EXPECT_NEAR(b.yaw, 0.0, 0.01);
  walk(planPath(b, {compose(b, {0.3, 0, 0})}), 30);
  // 0.3 m ahead in odom is 0.3 m along the world's +y here.
  const Eigen::Vector3d base = basePosition(sim);
  EXPECT_NEAR(base.x(), 1.0, 0.03);
  EXPECT_NEAR(base.y(), -0.5 + 0.3 + 0.016, 0.03);
  expectAccurate("placed anew");
}

// Placed heading west, where the world's yaw wraps from +pi to -pi (a route's start: 3.141593,
// just beyond pi): the walk is the same as along any other heading.
class PlacedHeading : public Walking, public ::testing::WithParamInterface<double> {};
TEST_P(PlacedHeading, WalksAMetreAhead) {
  sim.place(1.0, 2.0, GetParam());
  ctl.reset();
  stand();
  const ril_common::Pose2 b = body();
  walk(planPath(b, {compose(b, {1.0, 0, 0})}), 40);
  EXPECT_EQ(ctl.state(), WalkingState::kStanding) << ctl.fallReason();
  const Eigen::Vector3d base = basePosition(sim);
  EXPECT_NEAR(base.x(), 1.0 + std::cos(GetParam()) * 1.016, 0.05);
  EXPECT_NEAR(base.y(), 2.0 + std::sin(GetParam()) * 1.016, 0.05);
}
INSTANTIATE_TEST_SUITE_P(Walking, PlacedHeading, ::testing::Values(0.0, M_PI / 2, 3.141593, -M_PI, -3.141593));

// The state estimator calibrates its gyroscope with the robot standing: until it is ready a
// plan is refused as not ready (try again), then taken.
TEST_F(Walking, TakesNoPlanWhileTheStateEstimatorCalibrates) {
  run(0.001);
  const ril_common::Pose2 b = body();
  const PlanStatus early = ctl.setPlan({planPath(b, {compose(b, {0.3, 0, 0})})});
  EXPECT_FALSE(early.accepted);
  EXPECT_FALSE(early.ready);
  EXPECT_NE(early.message.find("state estimator"), std::string::npos) << early.message;
  EXPECT_FALSE(sim.estimator().ready());
  run(60, [&] { return ctl.ready(); });
  EXPECT_GE(sim.timeNs() * 1e-9, SimulatorOptions().estimator.attitude.standingTime());
  ASSERT_TRUE(ctl.setPlan({planPath(b, {compose(b, {0.3, 0, 0})})}).accepted);
  run(20, [&] { return ctl.state() == WalkingState::kStanding; });
  EXPECT_NEAR(basePosition(sim).x(), 0.3 + 0.016, 0.03);
}

// A robot without an IMU walks on its legs' odometry, ready at once.
class WalkingWithoutImu : public Walking {
 protected:
  static SimulatorOptions noImu() {
    SimulatorOptions o;
    o.imu_link = "";
    return o;
  }
  WalkingWithoutImu() : Walking({}, noImu()) {}
};

// A plan given at the first update: the first step waits for the walking posture.
TEST_F(WalkingWithoutImu, TakesAPlanRightAtTheStart) {
  run(0.001);
  const ril_common::Pose2 b = body();
  ASSERT_TRUE(ctl.setPlan({planPath(b, {compose(b, {0.3, 0, 0})})}).accepted);
  run(20, [&] { return ctl.state() == WalkingState::kStanding; });
  EXPECT_EQ(ctl.state(), WalkingState::kStanding) << ctl.fallReason();
  EXPECT_NEAR(basePosition(sim).x(), 0.3 + 0.016, 0.03);
}

}  // namespace
}  // namespace ode_humanoid_sim
