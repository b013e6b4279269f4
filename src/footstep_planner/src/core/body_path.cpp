#include "footstep_planner/body_path.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <cmath>

#include "footstep_planner/collision.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace footstep_planner {

using ril_common::Pose2;

namespace {

// Uniform SE(2) samples from its own seeded generator (OMPL's default samplers draw their seeds
// from a process-wide sequence, so a second call would sample differently).
class SeededSE2Sampler : public ob::StateSampler {
 public:
  SeededSE2Sampler(const ob::StateSpace* space, unsigned seed) : ob::StateSampler(space) { rng_.setLocalSeed(seed); }
  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::SE2StateSpace>()->getBounds();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]));
    s->setYaw(rng_.uniformReal(-M_PI, M_PI));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    const auto* n = near->as<ob::SE2StateSpace::StateType>();
    s->setXY(n->getX() + rng_.uniformReal(-distance, distance), n->getY() + rng_.uniformReal(-distance, distance));
    s->setYaw(n->getYaw() + rng_.uniformReal(-distance, distance));
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    const auto* m = mean->as<ob::SE2StateSpace::StateType>();
    s->setXY(rng_.gaussian(m->getX(), stdDev), rng_.gaussian(m->getY(), stdDev));
    s->setYaw(rng_.gaussian(m->getYaw(), stdDev));
    space_->enforceBounds(state);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, unsigned seed) : og::PathSimplifier(si) { rng_.setLocalSeed(seed); }
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, unsigned seed) : og::RRTConnect(si) { rng_.setLocalSeed(seed); }
};

}  // namespace

std::vector<Pose2> planBodyPath(const ril_common::DistanceMap& map, const FootstepPlannerOptions& o, const Pose2& start,
                                const Pose2& goal, std::string* reason, double spacing) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const ril_common::OccupancyGrid& g = map.grid();
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin_x);
  bounds.setLow(1, g.origin_y);
  bounds.setHigh(0, g.origin_x + g.width * g.resolution);
  bounds.setHigh(1, g.origin_y + g.height * g.resolution);
  space->setBounds(bounds);
  const unsigned seed = o.body_path_seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSE2Sampler>(s, seed); });

  // The standing footprint: both foot rectangles and the space between them.
  const RectangleChecker footprint(o.foot_size_x / 2 + o.body_path_clearance,
                                   (o.foot_separation + o.foot_size_y) / 2 + o.body_path_clearance, o.collision_check);
  const auto centre = [&](double x, double y, double yaw) {
    return ril_common::compose({x, y, yaw}, {o.origin_shift_x, 0, 0});
  };
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&](const ob::State* state) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return footprint.free(map, centre(s->getX(), s->getY(), s->getYaw()));
  });
  const double extent = space->getMaximumExtent();
  ss.getSpaceInformation()->setStateValidityCheckingResolution(std::max(g.resolution, 1e-3) / extent);
  ss.setPlanner(std::make_shared<SeededRRTConnect>(ss.getSpaceInformation(), seed));

  ob::ScopedState<ob::SE2StateSpace> s(space), e(space);
  s->setXY(start.x, start.y);
  s->setYaw(start.yaw);
  e->setXY(goal.x, goal.y);
  e->setYaw(goal.yaw);
  space->enforceBounds(s.get());
  space->enforceBounds(e.get());
  if (!footprint.free(map, centre(start.x, start.y, start.yaw))) {
    *reason = "the standing footprint at the start collides";
    return {};
  }
  if (!footprint.free(map, centre(goal.x, goal.y, goal.yaw))) {
    *reason = "the standing footprint at the goal collides";
    return {};
  }
  ss.setStartAndGoalStates(s, e);
  // A count of iterations, not wall time: the same path however loaded the machine is.
  ob::IterationTerminationCondition iterations(o.body_path_iterations);
  if (ss.solve(iterations) != ob::PlannerStatus::EXACT_SOLUTION) {
    *reason = "OMPL found no body path within " + std::to_string(o.body_path_iterations) +
              " iterations of RRT-Connect (body_path/iterations)";
    return {};
  }
  og::PathGeometric path = ss.getSolutionPath();
  // Fixed numbers of steps (not a time budget) keep the result the same from run to run.
  SeededSimplifier simplifier(ss.getSpaceInformation(), seed);
  simplifier.reduceVertices(path, 200, 50);
  simplifier.shortcutPath(path, 200, 50);
  simplifier.smoothBSpline(path, 3);
  if (!path.check()) {  // the spline may cut a corner: fall back to the shortcut path
    path = ss.getSolutionPath();
    simplifier.reduceVertices(path, 200, 50);
    simplifier.shortcutPath(path, 200, 50);
  }
  path.interpolate(std::max<unsigned>(2, unsigned(std::ceil(path.length() / spacing)) + 1));
  std::vector<Pose2> out;
  for (const ob::State* st : path.getStates()) {
    const auto* p = st->as<ob::SE2StateSpace::StateType>();
    out.push_back({p->getX(), p->getY(), p->getYaw()});
  }
  reason->clear();
  return out;
}

}  // namespace footstep_planner
