// The anytime footstep search on generated maps. Plans are checked independently of the
// planner's collision code: every foot rectangle sampled every 5 mm against the grid's cells,
// every step against the set's bounds (and the walking controller's checkSteps for our robot).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "footstep_planner/body_path.h"
#include "footstep_planner/collision.h"
#include "footstep_planner/footstep_search.h"
#include "footstep_planner/plan_refinement.h"
#include "footstep_planner/planning_map.h"
#include "footstep_planner/test_maps.h"

namespace footstep_planner {
namespace {

using ril_common::compose;
using ril_common::relative;
using ril_common::wrapAngle;

struct Query {
  std::string map;
  ril_common::Pose2 start, goal;  // body poses
};

const std::vector<Query>& queries() {
  static const std::vector<Query> q = {
      {"corridor", {0.5, 0.5, M_PI / 2}, {3.5, 0.5, -M_PI / 2}},
      {"narrow_gap", {1.0, 1.0, 0}, {1.0, 3.0, M_PI}},
      {"clutter", {0.4, 0.4, M_PI / 4}, {3.6, 3.6, M_PI / 4}},
      {"city_blocks", {2.8, 1.75, 0}, {5.8, 4.2, 0}},
  };
  return q;
}

ril_common::Pose2 sole(const FootstepPlannerOptions& o, const ril_common::Pose2& body, ril_common::Foot f) {
  return compose(body, {0, (f == ril_common::Foot::kLeft ? 0.5 : -0.5) * o.foot_separation, 0});
}

PlanRequest request(const FootstepPlannerOptions& o, const ril_common::Pose2& start, const ril_common::Pose2& goal) {
  PlanRequest r;
  r.left = sole(o, start, ril_common::Foot::kLeft);
  r.right = sole(o, start, ril_common::Foot::kRight);
  r.goal = goal;
  return r;
}

// An occupied (or off-map) cell under the foot rectangle, sampled every 5 mm and on its outline.
bool footHitsObstacle(const ril_common::OccupancyGrid& g, const FootstepPlannerOptions& o, const ril_common::Pose2& s, ril_common::Foot f) {
  const ril_common::Pose2 c = compose(s, {o.origin_shift_x, f == ril_common::Foot::kLeft ? o.origin_shift_y : -o.origin_shift_y, 0});
  const int nx = int(std::ceil(o.foot_size_x / 0.005)), ny = int(std::ceil(o.foot_size_y / 0.005));
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const ril_common::Pose2 p = compose(c, {(double(i) / nx - 0.5) * o.foot_size_x, (double(j) / ny - 0.5) * o.foot_size_y, 0});
      int ix, iy;
      if (!g.cellOf(p.x, p.y, &ix, &iy) || ril_common::OccupancyGrid::isObstacle(g.at(ix, iy))) return true;
    }
  return false;
}

// Every step: alternate feet, inside the set's bounds, no foot on an obstacle, a duration the
// controller accepts; the last two stand side by side at `goal`.
void expectValidPlan(const ril_common::OccupancyGrid& g, const FootstepPlannerOptions& o, const PlanRequest& r,
                     const PlanResult& p, const ril_common::Pose2& goal) {
  ril_common::Pose2 feet[2] = {r.left, r.right};
  for (size_t i = 0; i < p.steps.size(); ++i) {
    const ril_common::Footstep& s = p.steps[i];
    if (i > 0) {
      EXPECT_NE(s.foot, p.steps[i - 1].foot) << "step " << i;
    }
    const ril_common::Pose2 rel = relative(feet[1 - int(s.foot)], s.target);
    const double side = s.foot == ril_common::Foot::kLeft ? 1 : -1;
    const double x = rel.x, y = side * rel.y, th = side * rel.yaw;
    // Inside foot/max/..., or one of the set's steps (which may lie beyond them) up to the
    // state grid's rounding: half a cell's diagonal, half an angle bin.
    bool in_set = false;
    for (const StepDisplacement& d : o.footsteps)
      in_set = in_set || (std::hypot(x - d.x, y - d.y) <= o.cell_size * M_SQRT1_2 + 1e-6 &&
                          std::abs(wrapAngle(th - d.theta)) <= M_PI / o.num_angle_bins + 1e-6);
    EXPECT_TRUE(in_set || (x <= o.max_step.x + 1e-6 && x >= o.max_inverse_step.x - 1e-6 && y <= o.max_step.y + 1e-6 &&
                           y >= o.max_inverse_step.y - 1e-6 && th <= o.max_step.theta + 1e-6 &&
                           th >= o.max_inverse_step.theta - 1e-6))
        << "step " << i << " (" << x << ", " << y << ", " << th << ") out of bounds";
    EXPECT_FALSE(footHitsObstacle(g, o, s.target, s.foot)) << "step " << i << " at " << s.target.x << ", " << s.target.y;
    const double travel = std::hypot(s.target.x - feet[int(s.foot)].x, s.target.y - feet[int(s.foot)].y);
    EXPECT_GE(s.duration, o.min_duration);
    EXPECT_GE(s.duration * o.max_foot_speed, travel * (1 - 1e-9));
    feet[int(s.foot)] = s.target;
  }
  for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight}) {
    const ril_common::Pose2 want = sole(o, goal, f);
    EXPECT_NEAR(feet[int(f)].x, want.x, 1e-6) << ril_common::toString(f);
    EXPECT_NEAR(feet[int(f)].y, want.y, 1e-6) << ril_common::toString(f);
    EXPECT_NEAR(wrapAngle(feet[int(f)].yaw - want.yaw), 0, 1e-6) << ril_common::toString(f);
  }
}

// The same steps, cost and epsilon: the same plan.
void expectSameSteps(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.epsilon, b.epsilon);
  EXPECT_EQ(a.cost, b.cost);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].foot, b.steps[i].foot);
    EXPECT_EQ(a.steps[i].target.x, b.steps[i].target.x);
    EXPECT_EQ(a.steps[i].target.y, b.steps[i].target.y);
    EXPECT_EQ(a.steps[i].target.yaw, b.steps[i].target.yaw);
  }
}

class FootstepSearch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    asimo_ = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_asimo.yaml");
    asimo_.allocated_time = 2.0;
    humanoid_ = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_humanoid.yaml");
    for (const std::string& name : test_maps::names()) maps_[name] = ril_common::DistanceMap(test_maps::make(name));
  }
  static FootstepPlannerOptions asimo_, humanoid_;
  static std::map<std::string, ril_common::DistanceMap> maps_;
};
FootstepPlannerOptions FootstepSearch::asimo_, FootstepSearch::humanoid_;
std::map<std::string, ril_common::DistanceMap> FootstepSearch::maps_;

TEST_F(FootstepSearch, AsimoPlansOnGeneratedMapsAreValidAndImprove) {
  FootstepPlanner planner(asimo_);
  for (const Query& q : queries()) {
    SCOPED_TRACE(q.map);
    const ril_common::DistanceMap& map = maps_.at(q.map);
    const PlanRequest r = request(asimo_, q.start, q.goal);
    const PlanResult p = planner.plan(map, r);
    ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
    ASSERT_GE(p.steps.size(), 4u);
    expectValidPlan(map.grid(), asimo_, r, p, q.goal);
    EXPECT_FALSE(p.body_path.empty()) << p.body_path_reason;
    // Anytime: every iteration's plan costs no more than the one before; the first is inflated.
    ASSERT_FALSE(p.iterations.empty());
    EXPECT_DOUBLE_EQ(p.iterations.front().epsilon, asimo_.initial_epsilon);
    for (size_t i = 1; i < p.iterations.size(); ++i) {
      EXPECT_LE(p.iterations[i].cost, p.iterations[i - 1].cost + 1e-9);
      EXPECT_LT(p.iterations[i].epsilon, p.iterations[i - 1].epsilon);
    }
    // The plan is the last completed iteration's, or a cheaper one that the iteration cut short by
    // the budget or the state limit found, proven within the same bound.
    EXPECT_LE(p.cost, p.iterations.back().cost + 1e-9);
    EXPECT_EQ(p.epsilon, p.iterations.back().epsilon);
    // The cost is the set's: each step's length from the stance sole plus step_cost.
    double cost = 0;
    ril_common::Pose2 feet[2] = {r.left, r.right};
    for (const ril_common::Footstep& s : p.steps) {
      cost += std::hypot(s.target.x - feet[1 - int(s.foot)].x, s.target.y - feet[1 - int(s.foot)].y) + asimo_.step_cost;
      feet[int(s.foot)] = s.target;
    }
    EXPECT_NEAR(p.cost, cost, 1e-6);
    std::printf("[ timing ] %-12s first %.2f ms (eps %.1f), final %.1f ms eps %.2f, %ld expansions, %zu steps, "
                "cost %.3f (first %.3f)\n",
                q.map.c_str(), 1e3 * p.time_to_first, p.iterations.front().epsilon, 1e3 * p.time_total, p.epsilon,
                p.expansions, p.steps.size(), p.cost, p.iterations.front().cost);
  }
}

TEST_F(FootstepSearch, HumanoidPlanPassesTheWalkingControllersCheck) {
  FootstepPlanner planner(humanoid_);
  const ril_common::StepLimits limits = ril_common::loadStepLimits(STEP_LIMITS);
  const ril_common::DistanceMap& map = maps_.at("narrow_gap");
  const PlanRequest r = request(humanoid_, {2.4, 1.5, 0.3}, {3.3, 2.5, M_PI / 2});
  const PlanResult p = planner.plan(map, r);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  expectValidPlan(map.grid(), humanoid_, r, p, r.goal);
  const auto v = ril_common::checkSteps(limits, r.left, r.right, p.steps);
  EXPECT_TRUE(v.ok()) << v.message;
  std::printf("[ timing ] humanoid gap: first %.2f ms, final %.1f ms eps %.2f, %ld expansions, %zu steps\n",
              1e3 * p.time_to_first, 1e3 * p.time_total, p.epsilon, p.expansions, p.steps.size());
}

// On a map of 5 cm cells (coarse_maps: 2.5 cm / 72 bins) the humanoid's plan still passes the
// walking controller's check: the set's steps snapped within the bounds.
TEST_F(FootstepSearch, HumanoidPlanOnACoarseMapPassesTheWalkingControllersCheck) {
  FootstepPlanner planner(humanoid_);
  const ril_common::StepLimits limits = ril_common::loadStepLimits(STEP_LIMITS);
  const ril_common::OccupancyGrid gap = test_maps::narrowGap(0.05);
  const ril_common::DistanceMap map(gap);
  const PlanRequest r = request(humanoid_, {2.4, 1.5, 0.3}, {3.3, 2.5, M_PI / 2});
  const PlanResult p = planner.plan(map, r);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_DOUBLE_EQ(p.cell_size, 0.025);
  EXPECT_FALSE(p.refine);
  expectValidPlan(gap, humanoid_.forMap(0.05), r, p, r.goal);
  const auto v = ril_common::checkSteps(limits, r.left, r.right, p.steps);
  EXPECT_TRUE(v.ok()) << v.message;
}

TEST_F(FootstepSearch, EasyMapConvergesToEpsilonOne) {
  ril_common::OccupancyGrid room(200, 200, 0.01, 0, 0);
  FootstepPlanner planner(asimo_);
  const PlanRequest r = request(asimo_, {0.5, 0.5, 0}, {1.5, 1.2, 0.5});
  const PlanResult p = planner.plan(ril_common::DistanceMap(room), r);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_DOUBLE_EQ(p.epsilon, 1.0);
  EXPECT_EQ(p.reason, "") << "converged: no limit to name";
  EXPECT_GE(p.iterations.size(), 2u);
  expectValidPlan(room, asimo_, r, p, r.goal);
  // Optimal at least against a straight line: each stride covers at most the longest step.
  EXPECT_GE(p.steps.size(), size_t(std::floor(std::hypot(1.0, 0.7) / 0.26)));
}

TEST_F(FootstepSearch, UnreachableGoalIsApproximateWithReason) {
  // The goal is shut in a box of walls in the middle of a room.
  ril_common::OccupancyGrid g(300, 300, 0.01, 0, 0);
  for (int i = 150; i < 270; ++i)
    for (int k = 0; k < 5; ++k) g.at(i, 150 + k) = g.at(i, 265 + k) = g.at(150 + k, i) = g.at(265 + k, i) = ril_common::OccupancyGrid::kOccupied;
  const ril_common::DistanceMap map(g);
  FootstepPlanner planner(asimo_);
  const PlanRequest r = request(asimo_, {0.5, 0.5, 0}, {2.1, 2.1, 0});
  const PlanResult p = planner.plan(map, r);
  ASSERT_TRUE(p.status == PlanStatus::kApproximate || p.status == PlanStatus::kInfeasibleGoal) << toString(p.status);
  EXPECT_FALSE(p.reason.empty());
  ASSERT_EQ(p.status, PlanStatus::kApproximate) << p.reason;
  // It ends outside the box, nearer the goal than the start, standing.
  expectValidPlan(g, asimo_, r, p, p.goal);
  EXPECT_LT(std::hypot(p.goal.x - 2.1, p.goal.y - 2.1), std::hypot(0.5 - 2.1, 0.5 - 2.1) - 0.5);
  EXPECT_TRUE(p.goal.x < 1.5 || p.goal.y < 1.5);
  // The stand-in's nested plan inherits an infinite time budget: bounded by expansions alone,
  // the same plan as with a budget of 1000 s.
  FootstepPlannerOptions bounded = asimo_;
  bounded.max_expansions = 3000;
  bounded.allocated_time = std::numeric_limits<double>::infinity();
  FootstepPlanner unbounded_planner(bounded);
  const PlanResult u = unbounded_planner.plan(map, r);
  PlanRequest long_budget = r;
  long_budget.time_budget = 1000;
  const PlanResult l = unbounded_planner.plan(map, long_budget);
  ASSERT_EQ(u.status, PlanStatus::kApproximate) << u.reason;
  EXPECT_EQ(u.expansions, bounded.max_expansions);
  EXPECT_EQ(u.expansions, l.expansions);
  EXPECT_EQ(u.goal.x, l.goal.x);
  EXPECT_EQ(u.goal.y, l.goal.y);
  expectSameSteps(u, l);
}

TEST_F(FootstepSearch, GoalInAWallIsInfeasible) {
  FootstepPlanner planner(asimo_);
  const PlanResult p = planner.plan(maps_.at("narrow_gap"), request(asimo_, {1.0, 1.0, 0}, {1.0, 2.0, 0}));
  EXPECT_EQ(p.status, PlanStatus::kInfeasibleGoal);
  EXPECT_NE(p.reason.find("goal"), std::string::npos) << p.reason;
  EXPECT_TRUE(p.steps.empty());
}

TEST_F(FootstepSearch, StartInAWallIsInfeasible) {
  FootstepPlanner planner(asimo_);
  const PlanResult p = planner.plan(maps_.at("narrow_gap"), request(asimo_, {1.0, 1.97, 0}, {1.0, 3.0, 0}));
  EXPECT_EQ(p.status, PlanStatus::kInfeasibleStart);
  EXPECT_NE(p.reason.find("foot"), std::string::npos) << p.reason;
  const PlanResult off = planner.plan(maps_.at("narrow_gap"), request(asimo_, {-1.0, 1.0, 0}, {1.0, 3.0, 0}));
  EXPECT_EQ(off.status, PlanStatus::kInfeasibleStart);
}

TEST_F(FootstepSearch, AStartWithinTheClearanceStepsOutOfIt) {
  // A wall at x >= 1.50; the robot stands beside it heading +y, its right foot's outer edge
  // 0.04 m from the wall, within the 0.08 m clearance (the wall seen better since it stopped).
  const FootstepPlannerOptions& o = humanoid_;
  ril_common::OccupancyGrid obstacles(300, 250, 0.01, 0.0, 0.0);
  for (int iy = 0; iy < obstacles.height; ++iy)
    for (int ix = 150; ix < 160; ++ix) obstacles.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
  const double x = 1.50 - 0.04 - o.foot_size_y / 2 - o.foot_separation / 2;
  const PlanRequest r = request(o, {x, 0.8, M_PI / 2}, {0.9, 1.8, M_PI / 2});
  const FootChecker feet(o);
  const std::vector<ril_common::Rectangle> standing = {feet.footprint(r.left, ril_common::Foot::kLeft), feet.footprint(r.right, ril_common::Foot::kRight)};
  const ril_common::DistanceMap full(planningCanvas(&obstacles, {r.goal}, 1.0, 0.01, 0.08));
  const ril_common::DistanceMap spared(planningCanvas(&obstacles, {r.goal}, 1.0, 0.01, 0.08, standing));
  FootstepPlanner planner(o);
  EXPECT_EQ(planner.plan(full, r).status, PlanStatus::kInfeasibleStart);
  const PlanResult p = planner.plan(spared, r);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  expectValidPlan(spared.grid(), o, r, p, p.goal);
  // No foot comes nearer the wall than the start's (up to a cell), and the goal stance keeps
  // the whole clearance.
  for (size_t i = 0; i < p.steps.size(); ++i) {
    const ril_common::Rectangle f = feet.footprint(p.steps[i].target, p.steps[i].foot);
    const double reach = std::abs(std::cos(f.yaw)) * f.half_x + std::abs(std::sin(f.yaw)) * f.half_y;
    EXPECT_LE(f.x + reach, 1.50 - 0.04 + 0.01) << "step " << i;
  }
  ASSERT_GE(p.steps.size(), 2u);
  for (size_t i = p.steps.size() - 2; i < p.steps.size(); ++i)
    EXPECT_FALSE(footHitsObstacle(full.grid(), o, p.steps[i].target, p.steps[i].foot)) << "step " << i;
}

TEST_F(FootstepSearch, SameInputsSamePlan) {
  const Query& q = queries()[2];
  FootstepPlanner a(asimo_), b(asimo_);
  const PlanRequest r = request(asimo_, q.start, q.goal);
  const PlanResult pa = a.plan(maps_.at(q.map), r), pb = b.plan(maps_.at(q.map), r), pa2 = a.plan(maps_.at(q.map), r);
  for (const PlanResult* p : {&pb, &pa2}) {
    ASSERT_EQ(p->steps.size(), pa.steps.size());
    for (size_t i = 0; i < pa.steps.size(); ++i) {
      EXPECT_EQ(p->steps[i].foot, pa.steps[i].foot);
      EXPECT_EQ(p->steps[i].target.x, pa.steps[i].target.x);
      EXPECT_EQ(p->steps[i].target.y, pa.steps[i].target.y);
      EXPECT_EQ(p->steps[i].target.yaw, pa.steps[i].target.yaw);
    }
    EXPECT_EQ(p->expansions, pa.expansions);
    ASSERT_EQ(p->body_path.size(), pa.body_path.size());
    for (size_t i = 0; i < pa.body_path.size(); ++i) EXPECT_EQ(p->body_path[i].x, pa.body_path[i].x);
  }
}

// The plan's reason names the limit that stopped it and the epsilon reached.
void expectReasonNames(const PlanResult& p, const std::string& limit, double epsilon) {
  EXPECT_NE(p.reason.find(limit), std::string::npos) << p.reason;
  char eps[32];
  std::snprintf(eps, sizeof eps, "epsilon %.2f", epsilon);
  EXPECT_NE(p.reason.find(eps), std::string::npos) << p.reason;
}

// search/max_expansions: a budget in expansions ends the search at the same state whatever the
// wall-clock budget (when it binds first), so that a caller in lock-step gets the same plan on
// any machine; with an infinite time budget (footstep_planner_node's ~time_budget 0) on any
// machine however slow, where a finite one would end the search first.
TEST_F(FootstepSearch, ExpansionLimitGivesTheSamePlanWhateverTheTimeBudget) {
  const Query& q = queries()[2];  // clutter: far from converged after the limit
  const double kNoLimit = std::numeric_limits<double>::infinity();
  FootstepPlannerOptions o = asimo_;
  o.max_expansions = 6000;
  FootstepPlanner planner(o);
  PlanRequest r = request(o, q.start, q.goal);
  std::vector<PlanResult> results;
  for (const double budget : {2.0, 1000.0, kNoLimit}) {
    r.time_budget = budget;
    results.push_back(planner.plan(maps_.at(q.map), r));
    const PlanResult& p = results.back();
    ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
    EXPECT_EQ(p.expansions, o.max_expansions) << "budget " << budget;
    EXPECT_GT(p.epsilon, 1.0);
    // Solved short of epsilon 1: the reason names the limit and the epsilon reached.
    expectReasonNames(p, "search/max_expansions", p.epsilon);
    expectValidPlan(maps_.at(q.map).grid(), o, r, p, q.goal);
  }
  expectSameSteps(results[0], results[1]);
  expectSameSteps(results[0], results[2]);
  const PlanResult& a = results[0];
  // A machine slow enough that the wall clock binds first (here: a budget of 1 ns) plans
  // otherwise, or not at all; the options' infinite budget (the request's unset) never binds.
  r.time_budget = 1e-9;
  EXPECT_EQ(planner.plan(maps_.at(q.map), r).status, PlanStatus::kTimeout);
  r.time_budget = -1;
  FootstepPlannerOptions unbounded = o;
  unbounded.allocated_time = kNoLimit;
  const PlanResult by_options = FootstepPlanner(unbounded).plan(maps_.at(q.map), r);
  EXPECT_EQ(by_options.expansions, o.max_expansions);
  expectSameSteps(a, by_options);
  // Unlimited expansions, the same time: the search goes on past the limit.
  r.time_budget = 2.0;
  const PlanResult unlimited = FootstepPlanner(asimo_).plan(maps_.at(q.map), r);
  EXPECT_GT(unlimited.expansions, o.max_expansions);
  // Too few expansions for any plan: a timeout naming the limit, no steps.
  o.max_expansions = 5;
  const PlanResult starved = FootstepPlanner(o).plan(maps_.at(q.map), r);
  EXPECT_EQ(starved.status, PlanStatus::kTimeout);
  EXPECT_NE(starved.reason.find("max_expansions"), std::string::npos) << starved.reason;
  EXPECT_TRUE(starved.steps.empty());
  // search/max_expansions_retry: the search that found nothing goes on to 400 times the limit,
  // and finds the plan of a search begun with that limit; so does it without a time budget.
  FootstepPlannerOptions retry = o;
  retry.max_expansions_retry = 400;
  const PlanResult retried = FootstepPlanner(retry).plan(maps_.at(q.map), r);
  FootstepPlannerOptions begun = o;
  begun.max_expansions = 2000;
  const PlanResult direct = FootstepPlanner(begun).plan(maps_.at(q.map), r);
  ASSERT_EQ(retried.status, PlanStatus::kSolved) << retried.reason;
  EXPECT_GT(retried.expansions, o.max_expansions);
  EXPECT_EQ(retried.expansions, direct.expansions);
  EXPECT_EQ(retried.cost, direct.cost);
  ASSERT_EQ(retried.steps.size(), direct.steps.size());
  for (size_t i = 0; i < direct.steps.size(); ++i) EXPECT_EQ(retried.steps[i].target.x, direct.steps[i].target.x);
  retry.allocated_time = kNoLimit;
  PlanRequest by_options_budget = r;
  by_options_budget.time_budget = -1;
  const PlanResult retried_unbounded = FootstepPlanner(retry).plan(maps_.at(q.map), by_options_budget);
  EXPECT_EQ(retried_unbounded.expansions, direct.expansions);
  expectSameSteps(direct, retried_unbounded);
  // The request's own limit stands in for the options': the budgeted plan of above again.
  PlanRequest more = r;
  more.max_expansions = 6000;
  const PlanResult again = FootstepPlanner(o).plan(maps_.at(q.map), more);
  EXPECT_EQ(again.expansions, 6000);
  EXPECT_EQ(again.steps.size(), a.steps.size());
}

// A search stopped by a limit says which, and the epsilon it reached (issue 19: a plan that
// hit search/max_states answered "solved" with an empty reason).
TEST_F(FootstepSearch, AStateLimitSaysSoWithTheEpsilonReached) {
  const Query& q = queries()[2];  // clutter, on the set's own 1 cm / 64-bin lattice
  FootstepPlannerOptions o = asimo_;
  o.allocated_time = std::numeric_limits<double>::infinity();
  o.max_states = 60000;
  const PlanRequest r = request(o, q.start, q.goal);
  const PlanResult p = FootstepPlanner(o).plan(maps_.at(q.map), r);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_EQ(p.limit, PlanLimit::kStates);
  EXPECT_STREQ(toString(p.limit), "max_states");
  EXPECT_GT(p.epsilon, 1.0);
  expectReasonNames(p, "search/max_states", p.epsilon);
  expectValidPlan(maps_.at(q.map).grid(), o, r, p, q.goal);
  // Too few states for any plan: approximate, still naming the limit and the epsilon.
  o.max_states = 300;
  const PlanResult few = FootstepPlanner(o).plan(maps_.at(q.map), r);
  EXPECT_EQ(few.status, PlanStatus::kApproximate);
  EXPECT_EQ(few.limit, PlanLimit::kStates);
  EXPECT_DOUBLE_EQ(few.epsilon, o.initial_epsilon);
  expectReasonNames(few, "search/max_states", o.initial_epsilon);
  // The time budget: a timeout naming it and the epsilon.
  PlanRequest instant = r;
  instant.time_budget = 1e-9;
  const PlanResult timed = FootstepPlanner(asimo_).plan(maps_.at(q.map), instant);
  EXPECT_EQ(timed.status, PlanStatus::kTimeout);
  EXPECT_EQ(timed.limit, PlanLimit::kTime);
  EXPECT_NE(timed.reason.find("time budget"), std::string::npos) << timed.reason;
  EXPECT_NE(timed.reason.find("epsilon"), std::string::npos) << timed.reason;
  // Converged: no limit, no reason.
  ril_common::OccupancyGrid room(200, 200, 0.01, 0, 0);
  const PlanResult easy = FootstepPlanner(asimo_).plan(ril_common::DistanceMap(room), request(asimo_, {0.5, 0.5, 0}, {1.2, 0.6, 0}));
  ASSERT_EQ(easy.status, PlanStatus::kSolved) << easy.reason;
  EXPECT_EQ(easy.limit, PlanLimit::kNone);
  EXPECT_DOUBLE_EQ(easy.epsilon, 1.0);
  EXPECT_EQ(easy.reason, "");
}

TEST_F(FootstepSearch, FirstFootHonoured) {
  FootstepPlanner planner(asimo_);
  const Query& q = queries()[3];
  for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight}) {
    PlanRequest r = request(asimo_, q.start, q.goal);
    r.first_foot = int(f);
    const PlanResult p = planner.plan(maps_.at(q.map), r);
    ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
    ASSERT_FALSE(p.steps.empty());
    EXPECT_EQ(p.steps.front().foot, f);
    expectValidPlan(maps_.at(q.map).grid(), asimo_, r, p, q.goal);
  }
}

TEST_F(FootstepSearch, BodyPathKeepsTheStandingFootprintFree) {
  FootstepPlanner planner(asimo_);
  const Query& q = queries()[0];
  const PlanResult p = planner.plan(maps_.at(q.map), request(asimo_, q.start, q.goal));
  ASSERT_GE(p.body_path.size(), 2u);
  EXPECT_NEAR(p.body_path.front().x, q.start.x, 1e-6);
  EXPECT_NEAR(p.body_path.back().y, q.goal.y, 1e-6);
  const ril_common::OccupancyGrid& g = maps_.at(q.map).grid();
  for (const ril_common::Pose2& b : p.body_path)
    for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight})
      EXPECT_FALSE(footHitsObstacle(g, asimo_, sole(asimo_, b, f), f)) << b.x << ", " << b.y;
}

// body_path/iterations: RRT-Connect bounded by a count, not by wall time: the same path every
// time, however loaded the machine; too few iterations for the query: no path, and the reason.
TEST_F(FootstepSearch, BodyPathIsBoundedByIterations) {
  const Query& q = queries()[0];  // the U corridor: RRT-Connect needs 143 iterations here
  const ril_common::DistanceMap& map = maps_.at(q.map);
  std::string why_a = "-", why_b = "-";
  const std::vector<ril_common::Pose2> a = planBodyPath(map, asimo_, q.start, q.goal, &why_a);
  const std::vector<ril_common::Pose2> b = planBodyPath(map, asimo_, q.start, q.goal, &why_b);
  ASSERT_GE(a.size(), 2u) << why_a;
  EXPECT_EQ(why_a, "");
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << i;
    EXPECT_EQ(a[i].y, b[i].y) << i;
    EXPECT_EQ(a[i].yaw, b[i].yaw) << i;
  }
  FootstepPlannerOptions tiny = asimo_;
  tiny.body_path_iterations = 10;
  std::string why;
  EXPECT_TRUE(planBodyPath(map, tiny, q.start, q.goal, &why).empty());
  EXPECT_NE(why.find("OMPL found no body path within 10 iterations"), std::string::npos) << why;
  // The footstep plan does not need it: solved all the same, without the body path, with the reason.
  tiny.search_until_first_solution = true;
  const PlanResult p = FootstepPlanner(tiny).plan(map, request(tiny, q.start, q.goal));
  EXPECT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_TRUE(p.body_path.empty());
  EXPECT_EQ(p.body_path_reason, why);
}

// search/refine: the same search's plan, refined off the lattice, costs less (the lattice's
// optimum weaves) and stays valid; without it the plan is the lattice's.
TEST_F(FootstepSearch, RefinedPlansAreCheaperAndValid) {
  FootstepPlannerOptions raw = asimo_, refine = asimo_;
  raw.refine = false;
  refine.refine = true;
  FootstepPlanner refined(refine), lattice(raw);
  for (const Query& q : queries()) {
    SCOPED_TRACE(q.map);
    const ril_common::DistanceMap& map = maps_.at(q.map);
    const PlanRequest r = request(asimo_, q.start, q.goal);
    const PlanResult p = refined.plan(map, r), l = lattice.plan(map, r);
    ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
    ASSERT_EQ(l.status, PlanStatus::kSolved) << l.reason;
    EXPECT_EQ(l.cost, l.lattice_cost);
    EXPECT_NEAR(p.lattice_cost, l.cost, 1e-9);
    EXPECT_LT(p.cost, 0.99 * l.cost);
    EXPECT_LE(p.steps.size(), l.steps.size());
    expectValidPlan(map.grid(), asimo_, r, p, q.goal);
  }
}

// Issue 19: on a map of 5 cm cells the ASIMO set's file plans on coarse_maps' lattice (the map's
// cell, 32 bins, refined) and says so; on 1 cm and 2 cm maps the same file gives the very plan of
// the set's own lattice, as a file without coarse_maps does.
TEST_F(FootstepSearch, CoarseMapsPlanOnTheirOwnLatticeFinerMapsAsBefore) {
  FootstepPlannerOptions without = asimo_;
  without.coarse_maps = {};
  FootstepPlanner with_coarse(asimo_), plain(without);
  const ril_common::Pose2 start{0.6, 0.6, 0}, goal{2.4, 1.5, 0.5};
  for (const double resolution : {0.01, 0.02, 0.05}) {
    SCOPED_TRACE(resolution);
    const int cells = int(std::lround(3.0 / resolution));
    const ril_common::OccupancyGrid room(cells, int(std::lround(2.0 / resolution)), resolution, 0, 0);
    const ril_common::DistanceMap map(room);
    const PlanRequest r = request(asimo_, start, goal);
    const PlanResult p = with_coarse.plan(map, r);
    ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
    if (resolution < 0.04) {
      EXPECT_EQ(p.cell_size, asimo_.cell_size);
      EXPECT_EQ(p.num_angle_bins, asimo_.num_angle_bins);
      EXPECT_FALSE(p.refine);
      const PlanResult q = plain.plan(map, r);
      expectSameSteps(p, q);
      EXPECT_EQ(p.expansions, q.expansions);
    } else {
      EXPECT_DOUBLE_EQ(p.cell_size, resolution);
      EXPECT_EQ(p.num_angle_bins, 32);
      EXPECT_EQ(p.max_states, 1000000);
      EXPECT_TRUE(p.refine);
      EXPECT_DOUBLE_EQ(p.epsilon, 1.0);
      expectValidPlan(room, asimo_.forMap(resolution), r, p, goal);
      // The bound is the coarse lattice's too: below the optimal lattice plan's cost (from the
      // start state either foot may leave first).
      EXPECT_LE(std::min(with_coarse.costToGoBound(map, goal, r.left, ril_common::Foot::kLeft),
                         with_coarse.costToGoBound(map, goal, r.right, ril_common::Foot::kRight)),
                p.lattice_cost + 1e-9);
    }
  }
}

// A walk of 0.1 m strides beside a wall: refining it drops pairs of steps (none of its soles may
// move into the wall) and keeps its start and its closing stance.
TEST(PlanRefinement, DropsStepsOfAShortStridedWalkBesideAWall) {
  const FootstepPlannerOptions o = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_asimo.yaml");
  ril_common::OccupancyGrid g(250, 200, 0.01, 0, 0);
  // The right soles stand at y = 0.93, their rectangles' edge at 0.88: a wall 1 cm beyond it.
  for (int ix = 0; ix < 250; ++ix)
    for (int iy = 85; iy < 87; ++iy) g.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
  const ril_common::DistanceMap map(g);
  const ril_common::Pose2 start{0.5, 1.0, 0}, goal{1.7, 1.0, 0};
  const PlanRequest r = request(o, start, goal);
  std::vector<ril_common::Footstep> steps;
  ril_common::Pose2 feet[2] = {r.left, r.right};
  for (int i = 1; feet[0].x < goal.x - 1e-9 || feet[1].x < goal.x - 1e-9; ++i) {
    const ril_common::Foot f = i % 2 ? ril_common::Foot::kLeft : ril_common::Foot::kRight;
    ril_common::Pose2 to = feet[int(f)];
    to.x = std::min(goal.x, feet[1 - int(f)].x + 0.1);
    steps.push_back({f, to, o.step_duration});
    feet[int(f)] = to;
  }
  const auto cost = [&](const std::vector<ril_common::Footstep>& plan) {
    double c = 0;
    ril_common::Pose2 at[2] = {r.left, r.right};
    for (const ril_common::Footstep& s : plan) {
      c += std::hypot(s.target.x - at[1 - int(s.foot)].x, s.target.y - at[1 - int(s.foot)].y) + o.step_cost;
      at[int(s.foot)] = s.target;
    }
    return c;
  };
  PlanResult p;
  p.steps = steps;
  const RefinementStats stats = refinePlan(o, FootChecker(o), map, r.left, r.right, &p.steps);
  EXPECT_GT(stats.pairs_removed, 0);
  EXPECT_EQ(p.steps.size(), steps.size() - 2 * stats.pairs_removed);
  // 1.2 m at most 0.22 m ahead of the other foot a step, then the feet side by side.
  EXPECT_GE(p.steps.size(), size_t(std::ceil(1.2 / 0.22)) + 1);
  EXPECT_LT(cost(p.steps), cost(steps) - 2 * o.step_cost * stats.pairs_removed + 1e-9);
  EXPECT_EQ(p.steps.front().foot, steps.front().foot);
  // Durations are the caller's (the planner's): each swing within the speed limit.
  ril_common::Pose2 at[2] = {r.left, r.right};
  for (ril_common::Footstep& s : p.steps) {
    s.duration = std::max(o.min_duration, std::hypot(s.target.x - at[int(s.foot)].x, s.target.y - at[int(s.foot)].y) / o.max_foot_speed);
    at[int(s.foot)] = s.target;
  }
  expectValidPlan(g, o, r, p, goal);
  std::printf("[ refine ] %zu steps of 0.1 m strides -> %zu steps, cost %.3f -> %.3f\n", steps.size(), p.steps.size(),
              cost(steps), cost(p.steps));
  // The same input, the same refinement.
  std::vector<ril_common::Footstep> again = steps;
  refinePlan(o, FootChecker(o), map, r.left, r.right, &again);
  ASSERT_EQ(again.size(), p.steps.size());
  for (size_t i = 0; i < again.size(); ++i) EXPECT_EQ(again[i].target.x, p.steps[i].target.x);
}

}  // namespace
}  // namespace footstep_planner
