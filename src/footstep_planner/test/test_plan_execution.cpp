// PlanExecution (which stance a re-plan starts from) and the planning canvas.
#include <gtest/gtest.h>

#include <cmath>

#include "footstep_planner/plan_execution.h"
#include "footstep_planner/planning_map.h"

namespace footstep_planner {
namespace {

ril_common::Footstep step(ril_common::Foot foot, double x, double y) {
  ril_common::Footstep s;
  s.foot = foot;
  s.target = {x, y, 0.0};
  return s;
}

// Four steps forward from soles at y = +-0.05, left foot first.
std::vector<ril_common::Footstep> walk() {
  return {step(ril_common::Foot::kLeft, 0.06, 0.05), step(ril_common::Foot::kRight, 0.12, -0.05), step(ril_common::Foot::kLeft, 0.18, 0.05),
          step(ril_common::Foot::kRight, 0.18, -0.05)};
}

TEST(PlanExecution, StandingStanceIsTheMeasuredSoles) {
  PlanExecution e;
  EXPECT_FALSE(e.hasStance());
  e.setStanding({0, 0.05, 0}, {0, -0.05, 0});
  const Stance s = e.replanStance();
  EXPECT_EQ(s.replace_from, -1);
  EXPECT_EQ(s.first_foot, -1);
  EXPECT_DOUBLE_EQ(s.left.y, 0.05);
  EXPECT_DOUBLE_EQ(s.right.y, -0.05);
}

TEST(PlanExecution, WalkingStanceIsAfterTheStepsStarted) {
  PlanExecution e;
  e.setStanding({0, 0.05, 0}, {0, -0.05, 0});
  e.planAccepted(walk(), -1, 1.0);
  e.stepExecuted(0, ril_common::Foot::kLeft, {0.061, 0.049, 0.0});  // measured a millimetre off
  e.status(2, true, 1.6);                               // step 1 under way
  const Stance s = e.replanStance();
  EXPECT_EQ(s.replace_from, 2);
  EXPECT_EQ(s.first_foot, int(ril_common::Foot::kLeft));  // step 1 moved the right foot
  EXPECT_DOUBLE_EQ(s.left.x, 0.061);          // executed: as measured
  EXPECT_DOUBLE_EQ(s.right.x, 0.12);          // started, not executed: as planned
  const Stance later = e.replanStance(1);
  EXPECT_EQ(later.replace_from, 3);
  EXPECT_EQ(later.first_foot, int(ril_common::Foot::kRight));
  EXPECT_DOUBLE_EQ(later.left.x, 0.18);
}

TEST(PlanExecution, ReplacingKeepsTheStepsBefore) {
  PlanExecution e;
  e.setStanding({0, 0.05, 0}, {0, -0.05, 0});
  e.planAccepted(walk(), -1, 1.0);
  e.status(1, true, 1.2);
  e.planAccepted({step(ril_common::Foot::kRight, 0.1, -0.1), step(ril_common::Foot::kLeft, 0.1, 0.0)}, 1, 1.3);
  ASSERT_EQ(e.steps().size(), 3u);
  EXPECT_DOUBLE_EQ(e.steps()[0].target.x, 0.06);
  EXPECT_DOUBLE_EQ(e.steps()[1].target.y, -0.1);
}

TEST(PlanExecution, AStatusFromBeforeThePlanIsIgnoredAndStandingEndsIt) {
  PlanExecution e;
  e.setStanding({0, 0.05, 0}, {0, -0.05, 0});
  e.planAccepted(walk(), -1, 2.0);
  e.status(0, false, 1.99);  // sent before the plan was taken
  EXPECT_TRUE(e.walking());
  e.status(0, false, 2.001);  // sent before the controller took it, stamped after the planner's clock
  EXPECT_TRUE(e.walking());
  e.status(0, true, 2.01);
  for (int i = 0; i < 4; ++i) e.stepExecuted(i, walk()[i].foot, walk()[i].target);
  e.stepExecuted(4, ril_common::Foot::kLeft, {0.18, 0.051, 0.0});  // the controller closing the feet
  e.status(4, false, 4.5);
  EXPECT_FALSE(e.walking());
  // Standing, the stance is measured again (the feet may have slipped since they were set down).
  EXPECT_FALSE(e.hasStance());
  e.setStanding({0.182, 0.049, 0.01}, {0.18, -0.05, 0.0});
  const Stance s = e.replanStance();
  EXPECT_EQ(s.replace_from, -1);
  EXPECT_DOUBLE_EQ(s.left.x, 0.182);
  EXPECT_DOUBLE_EQ(s.left.y, 0.049);
  EXPECT_DOUBLE_EQ(s.left.yaw, 0.01);
}

TEST(PlanExecution, StandingTheControllersSolesAreTheStanceWalkingTheyAreNot) {
  PlanExecution e;
  const ril_common::Pose2 standing[2] = {{0.003, 0.052, 0.01}, {-0.002, -0.049, 0.0}};
  e.status(0, false, 1.0, standing);
  ASSERT_TRUE(e.hasStance());
  EXPECT_DOUBLE_EQ(e.replanStance().left.x, 0.003);
  EXPECT_DOUBLE_EQ(e.replanStance().right.y, -0.049);
  e.planAccepted(walk(), -1, 2.0);
  e.status(0, false, 2.001, standing);  // standing still, sent before the controller took the plan
  e.status(1, true, 2.5, standing);
  e.stepExecuted(0, walk()[0].foot, walk()[0].target);
  const Stance walking = e.replanStance();
  EXPECT_EQ(walking.replace_from, 1);
  EXPECT_DOUBLE_EQ(walking.left.x, walk()[0].target.x);  // as set down, not as the status said
  // Done: the controller's soles as it measures them now (it slipped 4 mm after the last step).
  const ril_common::Pose2 done[2] = {{0.184, 0.05, 0.0}, {0.18, -0.05, 0.0}};
  e.status(4, false, 4.5, done);
  EXPECT_FALSE(e.walking());
  EXPECT_EQ(e.replanStance().replace_from, -1);
  EXPECT_DOUBLE_EQ(e.replanStance().left.x, 0.184);
}

TEST(PlanExecution, FirstBlockedStep) {
  PlanExecution e;
  e.setStanding({0, 0.05, 0}, {0, -0.05, 0});
  e.planAccepted(walk(), -1, 1.0);
  const auto beyond = [](const ril_common::Footstep& s) { return s.target.x < 0.15; };
  EXPECT_EQ(e.firstBlockedStep(0, beyond), 2);
  EXPECT_EQ(e.firstBlockedStep(0, [](const ril_common::Footstep&) { return true; }), -1);
}

TEST(PlanningCanvas, CoversPointsAndKeepsObstacleCellsAligned) {
  ril_common::OccupancyGrid obstacles(10, 5, 0.02, 1.01, -0.03, ril_common::OccupancyGrid::kUnknown);
  obstacles.at(3, 2) = ril_common::OccupancyGrid::kOccupied;
  const ril_common::OccupancyGrid c = planningCanvas(&obstacles, {{0, 0, 0}, {3, 1, 0}}, 0.5, 0.05);
  EXPECT_DOUBLE_EQ(c.resolution, 0.02);
  EXPECT_LE(c.origin_x, -0.5);
  EXPECT_LE(c.origin_y, -0.5);
  EXPECT_GE(c.origin_x + c.width * c.resolution, 3.5 - 1e-9);
  EXPECT_GE(c.origin_y + c.height * c.resolution, 1.5 - 1e-9);
  int occupied = 0, ox = -1, oy = -1;
  for (int iy = 0; iy < c.height; ++iy)
    for (int ix = 0; ix < c.width; ++ix)
      if (c.at(ix, iy) == ril_common::OccupancyGrid::kOccupied) ++occupied, ox = ix, oy = iy;
  ASSERT_EQ(occupied, 1);  // unknown cells became free
  EXPECT_NEAR(c.cellCentreX(ox), obstacles.cellCentreX(3), 1e-9);
  EXPECT_NEAR(c.cellCentreY(oy), obstacles.cellCentreY(2), 1e-9);
}

TEST(PlanningCanvas, ClearanceGrowsObstacles) {
  ril_common::OccupancyGrid obstacles(20, 20, 0.01, 0.0, 0.0);
  obstacles.at(10, 10) = ril_common::OccupancyGrid::kOccupied;
  const ril_common::OccupancyGrid c = planningCanvas(&obstacles, {}, 0.0, 0.01, 0.03);
  int occupied = 0;
  for (int iy = 0; iy < c.height; ++iy)
    for (int ix = 0; ix < c.width; ++ix) {
      const double d = std::hypot(ix - 10, iy - 10) * 0.01;  // between cell centres
      if (d < 0.0299) {
        EXPECT_EQ(c.at(ix, iy), ril_common::OccupancyGrid::kOccupied) << ix << "," << iy;
      } else if (d > 0.0301) {
        EXPECT_EQ(c.at(ix, iy), ril_common::OccupancyGrid::kFree) << ix << "," << iy;
      }
      occupied += c.at(ix, iy) == ril_common::OccupancyGrid::kOccupied;
    }
  EXPECT_GT(occupied, 20);
}

TEST(PlanningCanvas, ClearanceSparesTheStandingFeetButNotTheirObstacles) {
  // A wall along x = 0.50 (cells 50, centres 0.505); a foot 0.20 by 0.10 m, 0.04 m from its
  // face, inside the 0.08 m clearance; a second foot over the wall itself.
  ril_common::OccupancyGrid obstacles(100, 100, 0.01, 0.0, 0.0);
  for (int iy = 0; iy < 100; ++iy) obstacles.at(50, iy) = ril_common::OccupancyGrid::kOccupied;
  const ril_common::Rectangle near{0.41, 0.30, 0, 0.05, 0.10}, over{0.50, 0.70, 0, 0.05, 0.10};
  const ril_common::OccupancyGrid c = planningCanvas(&obstacles, {}, 0.0, 0.01, 0.08, {near, over});
  const auto within = [](const ril_common::Rectangle& r, double x, double y, double grow) {  // a cell's centre
    return std::abs(x - r.x) < r.half_x + grow && std::abs(y - r.y) < r.half_y + grow;
  };
  int spared = 0;
  for (int iy = 0; iy < c.height; ++iy)
    for (int ix = 0; ix < c.width; ++ix) {
      const double x = c.cellCentreX(ix), y = c.cellCentreY(iy), d = std::abs(ix - 50) * 0.01;
      if (ix == 50) {
        EXPECT_EQ(c.at(ix, iy), ril_common::OccupancyGrid::kOccupied) << ix << "," << iy;
      } else if (within(near, x, y, 0) || within(over, x, y, 0)) {
        EXPECT_EQ(c.at(ix, iy), ril_common::OccupancyGrid::kFree) << ix << "," << iy;
        spared += d < 0.085;
      } else if (!within(near, x, y, 0.01) && !within(over, x, y, 0.01)) {  // not a cell at the feet's edge
        EXPECT_EQ(c.at(ix, iy), d < 0.085 ? ril_common::OccupancyGrid::kOccupied : ril_common::OccupancyGrid::kFree) << ix << "," << iy;
      }
    }
  EXPECT_GT(spared, 200);  // both feet's cells within the clearance
}

TEST(PlanningCanvas, WithoutObstaclesAllFree) {
  const ril_common::OccupancyGrid c = planningCanvas(nullptr, {{1, 1, 0}}, 0.5, 0.05);
  EXPECT_EQ(c.width, 20);
  EXPECT_EQ(c.height, 20);
  for (int8_t v : c.cells) EXPECT_EQ(v, ril_common::OccupancyGrid::kFree);
}

TEST(PlanExecution, ARefusalIsMadeAgainLaterOnlyWhileWalkingAndWithNoStepNamed) {
  PlanExecution e;
  e.setStanding({0, 0.05, 0}, {0, -0.05, 0});
  EXPECT_FALSE(e.retryRefused(-1));  // standing: a refusal is not a matter of timing
  e.planAccepted(walk(), -1, 1.0);
  e.status(1, true, 1.2);
  EXPECT_TRUE(e.retryRefused(-1));  // a step started while the plan was made
  EXPECT_FALSE(e.retryRefused(2));  // step 2 breaks a limit: one step later breaks it all the same
  EXPECT_EQ(PlanExecution::kPlanAttempts, 2);
}

TEST(PlanExecution, ApproximatePlansAreHandedOverOnlyWhenAllowed) {
  EXPECT_TRUE(executable(PlanStatus::kSolved, false));
  EXPECT_FALSE(executable(PlanStatus::kApproximate, false));
  EXPECT_TRUE(executable(PlanStatus::kApproximate, true));
  for (PlanStatus s : {PlanStatus::kInfeasibleStart, PlanStatus::kInfeasibleGoal, PlanStatus::kTimeout})
    EXPECT_FALSE(executable(s, true)) << toString(s);
}

TEST(CanvasCache, KeptUntilTheGridTheFeetOrTheCoverChange) {
  const FootChecker feet{FootstepPlannerOptions()};
  CanvasCache cache(0.5, 0.05, 0.0);
  Stance stance;
  stance.left = {0, 0.05, 0};
  stance.right = {0, -0.05, 0};
  ril_common::OccupancyGrid grid(20, 20, 0.05, 0.0, -0.5);
  const int width = cache.get(&grid, stance, {0.8, 0, 0}, feet).grid().width;
  EXPECT_EQ(width, 36);  // x from -0.5 (start - margin) to 1.3 (goal + margin) in 5 cm cells
  // A grid seen since (an obstacle at x = 0.5): the cache keeps the old map until invalidated.
  int ix, iy;
  ASSERT_TRUE(grid.cellOf(0.52, 0.02, &ix, &iy));
  grid.at(ix, iy) = ril_common::OccupancyGrid::kOccupied;
  EXPECT_GT(cache.get(&grid, stance, {0.7, 0, 0}, feet).distance(0.52, 0.02), 0.0);  // covered: kept
  cache.invalidate();
  EXPECT_EQ(cache.get(&grid, stance, {0.7, 0, 0}, feet).distance(0.52, 0.02), 0.0);
  EXPECT_EQ(cache.last().grid().width, 34);  // made anew: x from -0.5 to 1.2
  EXPECT_EQ(cache.get(&grid, stance, {1.5, 0, 0}, feet).grid().width, 50);  // the goal beyond it: to 2.0
  Stance moved = stance;
  moved.left.x = 0.06;
  grid.at(ix, iy) = ril_common::OccupancyGrid::kFree;  // not invalidated: only the feet make it anew
  EXPECT_GT(cache.get(&grid, moved, {1.5, 0, 0}, feet).distance(0.52, 0.02), 0.0);
}

}  // namespace
}  // namespace footstep_planner
