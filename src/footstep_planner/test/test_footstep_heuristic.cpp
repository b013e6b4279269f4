// The search's heuristic against the optimum of the lattice found without one (Dijkstra,
// search/heuristic false) on small maps: epsilon 1 with the heuristic finds a plan as cheap, and
// the heuristic never exceeds the cost that remains along the optimal plan (its suffix is an
// upper bound of the optimal cost to go of every state on it). A 2 cm / 32-bin lattice keeps
// Dijkstra fast; the heuristic's tables are built from whatever lattice the options give.
#include <gtest/gtest.h>

#include <cmath>

#include "footstep_planner/footstep_search.h"
#include "footstep_planner/test_maps.h"

namespace footstep_planner {
namespace {

using ril_common::compose;

FootstepPlannerOptions latticeOptions(bool heuristic) {
  FootstepPlannerOptions o = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_asimo.yaml");
  o.cell_size = 0.02;
  o.num_angle_bins = 32;
  o.initial_epsilon = 1;
  o.max_states = 5000000;
  o.allocated_time = 60;
  o.use_heuristic = heuristic;
  o.refine = false;  // the lattice's own optimum and its steps
  return o;
}

// 1.6 m x 1.6 m, 1 cm cells, a border and one box.
ril_common::DistanceMap smallMap() {
  ril_common::OccupancyGrid g(160, 160, 0.01, 0, 0);
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix) {
      const bool border = ix < 3 || iy < 3 || ix >= g.width - 3 || iy >= g.height - 3;
      const bool box = ix >= 70 && ix < 100 && iy >= 60 && iy < 95;
      if (border || box) g.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
    }
  return ril_common::DistanceMap(g);
}

// The cost of a step as the planner defines it (humanoid_navigation's): the swing sole's
// distance from the stance sole + step_cost + diff_angle_cost |turn|.
double stepCost(const FootstepPlannerOptions& o, const ril_common::Pose2& stance, const ril_common::Pose2& target) {
  return std::hypot(target.x - stance.x, target.y - stance.y) + o.step_cost +
         o.diff_angle_cost * std::abs(ril_common::wrapAngle(target.yaw - stance.yaw));
}

TEST(FootstepHeuristic, BelowTheOptimalCostToGoAndEpsilonOneIsOptimal) {
  const ril_common::DistanceMap map = smallMap();
  struct Query {
    ril_common::Pose2 start, goal;
  };
  const std::vector<Query> queries = {
      {{0.3, 0.3, 0.0}, {1.3, 0.4, 0.0}},            // straight ahead
      {{0.3, 0.8, M_PI / 2}, {1.3, 0.8, M_PI / 2}},   // sideways, past the box
      {{0.3, 0.3, M_PI / 4}, {1.3, 1.3, -M_PI / 2}},  // diagonal around the box, turning
      {{1.2, 0.3, 0.0}, {0.4, 0.35, 0.0}},            // backwards
      {{0.4, 1.3, 0.0}, {0.5, 1.3, M_PI}},            // turn on the spot
  };
  FootstepPlanner dijkstra(latticeOptions(false)), astar(latticeOptions(true));
  const FootstepPlannerOptions& o = astar.options();
  for (const Query& q : queries) {
    PlanRequest r;
    r.left = astar.standingSole(q.start, ril_common::Foot::kLeft);
    r.right = astar.standingSole(q.start, ril_common::Foot::kRight);
    r.goal = q.goal;
    const PlanResult best = dijkstra.plan(map, r);
    ASSERT_EQ(best.status, PlanStatus::kSolved) << best.reason;
    ASSERT_EQ(best.epsilon, 1.0);
    const PlanResult found = astar.plan(map, r);
    ASSERT_EQ(found.status, PlanStatus::kSolved) << found.reason;
    EXPECT_EQ(found.epsilon, 1.0);
    EXPECT_NEAR(found.cost, best.cost, 1e-9) << "epsilon 1 with the heuristic is not optimal";
    EXPECT_LT(found.expansions, best.expansions);

    // Along the optimal plan: the stance after each step but the closing two (whose poses are the
    // goal's, off the state grid), against the cost of the steps after it.
    std::vector<double> costs;
    ril_common::Pose2 feet[2] = {r.left, r.right};
    for (const ril_common::Footstep& s : best.steps) {
      costs.push_back(stepCost(o, feet[1 - int(s.foot)], s.target));
      feet[int(s.foot)] = s.target;
    }
    double total = 0;
    for (const double c : costs) total += c;
    EXPECT_NEAR(total, best.cost, 1e-9);
    for (const ril_common::Foot f : {ril_common::Foot::kLeft, ril_common::Foot::kRight}) {
      const double h = astar.costToGoBound(map, q.goal, f == ril_common::Foot::kLeft ? r.left : r.right, f);
      EXPECT_LE(h, best.cost + 1e-9);
      // Not a trivial bound: it knows least of walking sideways and backwards (~45 % there).
      EXPECT_GT(h, 0.4 * best.cost);
    }
    double remaining = total;
    for (size_t i = 0; i + 2 < best.steps.size(); ++i) {
      remaining -= costs[i];
      const double h = astar.costToGoBound(map, q.goal, best.steps[i].target, best.steps[i].foot);
      EXPECT_LE(h, remaining + 1e-6) << "step " << i << " of " << best.steps.size() << ", goal " << q.goal.x << ","
                                     << q.goal.y;
    }
  }
}

// On a map of 5 cm cells the 2-D distance goes around walls two cells thick, as on 1 cm maps:
// the margin of a coarse cell's clearance (half its diagonal and a map cell's) exceeds the
// ASIMO foot's inscribed radius there, and opened every cell, walls included (issue 19: the
// first plan on the S-shaped 10 m x 6 m map took seconds, the search lost behind the walls).
TEST(FootstepHeuristic, GoesAroundWallsOnCoarseMaps) {
  FootstepPlannerOptions o = loadFootstepPlannerOptions(CONFIG_DIR "/footsteps_asimo.yaml");
  o.cell_size = 0.03;
  o.num_angle_bins = 32;
  o.coarse_maps = {};  // this lattice on the 5 cm map too, not the file's coarse_maps
  FootstepPlanner planner(o);
  const ril_common::OccupancyGrid walled = test_maps::sWalls();
  const ril_common::OccupancyGrid border = [&] {  // the border only
    ril_common::OccupancyGrid g = walled;
    for (int iy = 2; iy < g.height - 2; ++iy)
      for (int ix = 2; ix < g.width - 2; ++ix) g.at(ix, iy) = ril_common::OccupancyGrid::kFree;
    return g;
  }();
  const ril_common::OccupancyGrid& open = border;
  const ril_common::Pose2 start{0.5, 0.5, 0}, goal{9.5, 5.5, 0};
  const ril_common::Pose2 sole = planner.standingSole(start, ril_common::Foot::kLeft);
  const double h_walls = planner.costToGoBound(ril_common::DistanceMap(walled), goal, sole, ril_common::Foot::kLeft);
  const double h_open = planner.costToGoBound(ril_common::DistanceMap(open), goal, sole, ril_common::Foot::kLeft);
  // The way around the walls is about 17-19 m, the straight line 10.3 m (the same h without the fix).
  EXPECT_GT(h_walls, 1.25 * h_open) << h_walls << " against " << h_open << " without the walls";
  // And the field is still a lower bound: from beside the goal, no more than the plan costs.
  const PlanRequest r{planner.standingSole({8.8, 5.2, 0}, ril_common::Foot::kLeft),
                      planner.standingSole({8.8, 5.2, 0}, ril_common::Foot::kRight), goal};
  const PlanResult p = planner.plan(ril_common::DistanceMap(walled), r);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_LE(planner.costToGoBound(ril_common::DistanceMap(walled), goal, r.left, ril_common::Foot::kLeft), p.cost + 1e-9);
}

}  // namespace
}  // namespace footstep_planner
