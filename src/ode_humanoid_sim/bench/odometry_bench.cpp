// The robot's state estimate (state_estimation's StateEstimator on the simulator's encoders,
// foot force sensors and IMU) against the ground truth (not a test; issue 18's drift target:
// under 3 % of the distance walked and under 3 degrees per 10 m). Walking scenarios at the
// route demo's pace, the walking controller on that estimate; per scenario the distance walked
// (the base's true path) and the estimate's position and heading error at the end, seen from
// where it started, and both per 10 m (the distance: the base's true path from step to step,
// without its sway); and the heading error of the legs' odometry alone, for comparison.
// Deterministic: the same arguments give the same figures on one machine.
//   devel/lib/ode_humanoid_sim/odometry_bench [--seed K]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ode_humanoid_sim/simulator.h"
#include "ode_humanoid_sim/walking_controller.h"
#include "step_paths.h"

using namespace ode_humanoid_sim;

namespace {

struct Scenario {
  const char* name;
  std::vector<ril_common::Pose2> waypoints;  // of the body, from where it stands (x ahead)
};

struct Drift {
  double distance = 0, position = 0, heading = 0;  // m, m, rad
  double legs_heading = 0;                          // rad, the legs' odometry alone
  bool fallen = false;
};

double yawOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

Drift walk(const RobotModel& robot, const ril_common::StepLimits& limits, const Scenario& scenario, unsigned seed) {
  SimulatorOptions options;
  options.physics.solver_seed = seed;
  options.imu_seed = streamSeed(seed, NoiseStream::kImu);
  Simulator sim(robot, {}, options);
  WalkingController ctl(robot, limits);
  std::vector<double> q;
  Drift d;
  Eigen::Vector3d last = sim.baseTruthInOdom().translation();
  size_t steps_seen = 0;
  const auto run = [&](double seconds, bool until_standing) {
    const int64_t end = sim.timeNs() + static_cast<int64_t>(seconds * 1e9);
    while (sim.timeNs() < end && ctl.state() != WalkingState::kFallen) {
      ctl.update(sim.walkingSensors(), &q);
      sim.setTargets(q);
      sim.step();
      if (ctl.executedSteps().size() != steps_seen) {  // the base at each step's end: no sway
        steps_seen = ctl.executedSteps().size();
        const Eigen::Vector3d now = sim.baseTruthInOdom().translation();
        d.distance += (now - last).head<2>().norm();
        last = now;
      }
      if (until_standing && ctl.state() == WalkingState::kStanding) return;
    }
  };
  run(std::max(1.5, options.estimator.attitude.standingTime() + 0.01), false);  // the estimator calibrates standing
  const ril_common::Pose2 l = ctl.footReference(ril_common::Foot::kLeft), r = ctl.footReference(ril_common::Foot::kRight);
  const ril_common::Pose2 body{0.5 * (l.x + r.x), 0.5 * (l.y + r.y), l.yaw + 0.5 * ril_common::wrapAngle(r.yaw - l.yaw)};
  std::vector<ril_common::Pose2> waypoints;
  for (const ril_common::Pose2& w : scenario.waypoints) waypoints.push_back(compose(body, w));
  const std::vector<ril_common::Footstep> plan = planPath(limits, body, waypoints, 0.55, 0.07, 0.04, 0.3);
  if (!ctl.setPlan({plan}).accepted) {
    std::fprintf(stderr, "%s: plan refused\n", scenario.name);
    std::exit(1);
  }
  last = sim.baseTruthInOdom().translation();
  run(plan.size() * 0.6 + 10.0, true);
  d.fallen = ctl.state() == WalkingState::kFallen;
  const Eigen::Isometry3d truth = sim.baseTruthInOdom(), odom = sim.baseInOdom();
  d.position = (odom.translation() - truth.translation()).head<2>().norm();
  d.heading = std::abs(ril_common::wrapAngle(yawOf(odom.linear()) - yawOf(truth.linear())));
  d.legs_heading = std::abs(ril_common::wrapAngle(yawOf(sim.estimator().legs().baseInOdom().linear()) - yawOf(truth.linear())));
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned seed = 1;
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--seed") seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
  const RobotModel robot = RobotModel::fromUrdfFile(HUMANOID_URDF);
  const ril_common::StepLimits limits = ril_common::loadStepLimits(STEP_LIMITS);
  const std::vector<Scenario> scenarios = {
      {"straight 10 m", {{10, 0, 0}}},
      {"square 2 m, left turns", {{2, 0, 0}, {2, 0, M_PI / 2}, {2, 2, M_PI / 2}, {2, 2, M_PI}, {0, 2, M_PI}, {0, 2, -M_PI / 2}, {0, 0, -M_PI / 2}, {0, 0, 0}}},
      {"zigzag 6 m", {{2, 0, 0}, {2, 0, 0.8}, {3.4, 1.4, 0.8}, {3.4, 1.4, 0}, {5.4, 1.4, 0}}},
      {"sideways 1 m", {{0, 1, 0}}},
      {"turn in place 4 x 90 deg", {{0, 0, M_PI / 2}, {0, 0, M_PI}, {0, 0, -M_PI / 2}, {0, 0, 0}}},
  };
  std::printf("| scenario | walked (m) | position error (m) | per 10 m (%%) | heading error (deg) | per 10 m (deg) | legs alone: heading error (deg) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const auto perTenMetres = [](double value, double distance, const char* format) {
    if (distance < 1.0) return std::string("-");  // turning in place: no distance to speak of
    char buf[32];
    std::snprintf(buf, sizeof buf, format, value * 10.0 / distance);
    return std::string(buf);
  };
  for (const Scenario& s : scenarios) {
    const Drift d = walk(robot, limits, s, seed);
    std::printf("| %s%s | %.2f | %.3f | %s | %.2f | %s | %.2f |\n", s.name, d.fallen ? " (fell)" : "", d.distance, d.position,
                perTenMetres(10 * d.position, d.distance, "%.2f").c_str(), d.heading * 180 / M_PI,
                perTenMetres(d.heading * 180 / M_PI, d.distance, "%.2f").c_str(), d.legs_heading * 180 / M_PI);
  }
  return 0;
}
