// Walking robustness (not a test): seeded random walks over ground strewn with low bumps that
// the walking controller does not know of (thin static boxes, as a paving stone's edge or a
// kerb line's paint would be), counted by whether they end without a fall, per bump height.
// Each walk heads for random points of a 3 m square, turning on the way, at the route demo's
// pace; a swing foot that meets a bump comes down early, as one does on a robot tilted a
// little. Deterministic: the same arguments give the same figures on one machine.
//   devel/lib/ode_humanoid_sim/walk_robustness_bench [--walks N] [--steps S] [--seed K] [--step-height M]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "ode_humanoid_sim/simulator.h"
#include "ode_humanoid_sim/walking_controller.h"
#include "step_paths.h"

using namespace ode_humanoid_sim;

namespace {

// `count` bumps `height` m high, 3-8 cm a side, turned at random, within `half` m of the origin
// (none under the robot's start).
std::vector<WorldBox> bumps(std::mt19937& rng, int count, double height, double half) {
  std::uniform_real_distribution<double> pos(-half, half), side(0.03, 0.08), yaw(0, M_PI);
  std::vector<WorldBox> out;
  while (static_cast<int>(out.size()) < count) {
    WorldBox b;
    const double x = pos(rng), y = pos(rng);
    if (std::hypot(x, y) < 0.3) continue;
    b.name = b.model = "bump_" + std::to_string(out.size());
    b.pose.translation() = Eigen::Vector3d(x, y, height / 2);
    b.pose.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    b.size = Eigen::Vector3d(side(rng), side(rng), height);
    out.push_back(b);
  }
  return out;
}

// Random points of the square to walk through, facing each from the last, until the plan has
// at least `steps` steps.
std::vector<ril_common::Footstep> randomWalk(std::mt19937& rng, const ril_common::StepLimits& limits, const ril_common::Pose2& body, int steps) {
  std::uniform_real_distribution<double> pos(-1.5, 1.5);
  std::vector<ril_common::Pose2> waypoints;
  ril_common::Pose2 last = body;
  std::vector<ril_common::Footstep> plan;
  while (static_cast<int>(plan.size()) < steps) {
    const double x = pos(rng), y = pos(rng);
    const double yaw = std::atan2(y - last.y, x - last.x);
    waypoints.push_back({last.x, last.y, yaw});  // turn towards it, then walk
    waypoints.push_back({x, y, yaw});
    last = waypoints.back();
    plan = planPath(limits, body, waypoints, 0.55, 0.07, 0.04, 0.3);
  }
  return plan;
}

struct WalkResult {
  bool fallen = false;
  int steps_executed = 0;
  std::string reason;
};

WalkResult walk(const RobotModel& robot, const ril_common::StepLimits& limits, const WalkingOptions& options,
                std::vector<WorldBox> ground, std::mt19937& rng, int steps) {
  Simulator sim(robot, std::move(ground), SimulatorOptions());
  WalkingController ctl(robot, limits, options);
  std::vector<double> q;
  const auto run = [&](double seconds, bool until_standing) {
    const int64_t end = sim.timeNs() + static_cast<int64_t>(seconds * 1e9);
    while (sim.timeNs() < end && ctl.state() != WalkingState::kFallen) {
      ctl.update(sim.walkingSensors(), &q);
      sim.setTargets(q);
      sim.step();
      if (until_standing && ctl.state() == WalkingState::kStanding) return;
    }
  };
  run(std::max(1.5, SimulatorOptions().estimator.attitude.standingTime() + 0.01), false);  // the estimator calibrates
  const ril_common::Pose2 l = ctl.footReference(ril_common::Foot::kLeft), r = ctl.footReference(ril_common::Foot::kRight);
  const ril_common::Pose2 body{0.5 * (l.x + r.x), 0.5 * (l.y + r.y), l.yaw + 0.5 * ril_common::wrapAngle(r.yaw - l.yaw)};
  const std::vector<ril_common::Footstep> plan = randomWalk(rng, limits, body, steps);
  WalkResult result;
  const PlanStatus status = ctl.setPlan({plan});
  if (!status.accepted) {
    result.reason = "plan refused: " + status.message;
    return result;
  }
  run(plan.size() * 0.6 + 10.0, true);
  result.fallen = ctl.state() == WalkingState::kFallen;
  result.steps_executed = static_cast<int>(ctl.executedSteps().size());
  result.reason = ctl.fallReason();
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  int walks = 10, steps = 80;
  unsigned seed = 1;
  WalkingOptions options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--walks") walks = std::atoi(argv[i + 1]);
    else if (arg == "--steps") steps = std::atoi(argv[i + 1]);
    else if (arg == "--seed") seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (arg == "--step-height") options.step_height = std::atof(argv[i + 1]);
  }
  const RobotModel robot = RobotModel::fromUrdfFile(HUMANOID_URDF);
  const ril_common::StepLimits limits = ril_common::loadStepLimits(STEP_LIMITS);
  std::printf("walk_robustness_bench: %d walks of %d+ steps per bump height, seed %u, 400 bumps in a 4 m square, "
              "step height %.3f m\n", walks, steps, seed, options.step_height);
  std::printf("%10s %8s %8s %12s\n", "bump mm", "walks", "falls", "steps walked");
  for (const double height : {0.0, 0.003, 0.006, 0.009}) {
    int falls = 0, walked = 0;
    for (int w = 0; w < walks; ++w) {
      // The same walks at every height; the bumps' places their own.
      std::mt19937 path_rng(seed * 1000 + w), bump_rng(seed * 1000 + w + 500);
      std::vector<WorldBox> ground = height > 0 ? bumps(bump_rng, 400, height, 2.0) : std::vector<WorldBox>{};
      const WalkResult r = walk(robot, limits, options, std::move(ground), path_rng, steps);
      falls += r.fallen;
      walked += r.steps_executed;
      if (r.fallen || !r.reason.empty())
        std::printf("  %.0f mm walk %d: %s after %d steps\n", height * 1e3, w, r.reason.c_str(), r.steps_executed);
    }
    std::printf("%10.0f %8d %8d %12d\n", height * 1e3, walks, falls, walked);
  }
  return 0;
}
