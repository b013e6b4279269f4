// Walking timing (issue 4; not a test): the humanoid walks straight north along street x=0 of
// the miniature city with its stereo pair rendered every 0.1 s of sim time, as sim_node runs
// it (walking controller and physics at 1 kHz). Prints the real-time factor, the walking
// speed reached and the step period, for each stride/duration pair.
//   devel/lib/ode_humanoid_sim/walk_bench [--steps N] [--width W] [--height H]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ode_humanoid_sim/renderer.h"
#include "ode_humanoid_sim/simulator.h"
#include "ode_humanoid_sim/walking_controller.h"
#include "ode_humanoid_sim/world_model.h"

using namespace ode_humanoid_sim;

int main(int argc, char** argv) {
  int steps = 60, width = 320, height = 240;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--steps") steps = std::atoi(argv[i + 1]);
    else if (arg == "--width") width = std::atoi(argv[i + 1]);
    else if (arg == "--height") height = std::atoi(argv[i + 1]);
  }
  const RobotModel robot = RobotModel::fromUrdfFile(HUMANOID_URDF);
  const WorldModel world = WorldModel::fromSdfFile(CITY_WORLD);
  const ril_common::StepLimits limits = ril_common::loadStepLimits(STEP_LIMITS);
  const PinholeCamera camera = PinholeCamera::fromHorizontalFov(width, height, 1.0472);
  Renderer renderer(width, height);
  renderer.setScene(world.scene());
  std::vector<uint8_t> image(3 * width * height);
  const int eye[2] = {robot.linkIndex("stereo_left_optical_frame"), robot.linkIndex("stereo_right_optical_frame")};
  std::printf("walk_bench: %d steps north on street x=0, stereo %dx%d at 10 Hz\n", steps, width, height);
  std::printf("%8s %8s %10s %10s %8s %10s\n", "stride", "period", "sim s", "wall s", "RTF", "speed m/s");
  for (const auto& [stride, duration] : {std::pair{0.06, 0.5}, std::pair{0.078, 0.58}}) {
    SimulatorOptions options;
    options.start_y = 0.5;
    options.start_yaw = M_PI / 2;
    Simulator sim(robot, world.staticBoxes(), options);
    WalkingController walking(robot, limits);
    std::vector<double> q = sim.robot().targets();
    // Stand up to walking height while the state estimator calibrates.
    while (sim.timeNs() < 1500000000 || !walking.ready()) {
      walking.update(sim.walkingSensors(), &q);
      sim.setTargets(q);
      sim.step();
    }
    // odom starts at the start pose: x ahead (north), the soles 5 cm either side.
    ril_common::FootstepPlan plan;
    for (int k = 0; k < steps; ++k) {
      const ril_common::Foot foot = k % 2 ? ril_common::Foot::kRight : ril_common::Foot::kLeft;
      plan.steps.push_back({foot, {(k + 1) * stride, foot == ril_common::Foot::kLeft ? 0.05 : -0.05, 0.0}, duration});
    }
    plan.steps.push_back({steps % 2 ? ril_common::Foot::kRight : ril_common::Foot::kLeft,
                          {steps * stride, steps % 2 ? -0.05 : 0.05, 0.0}, duration});  // feet together
    const PlanStatus status = walking.setPlan(plan);
    if (!status.accepted) {
      std::printf("plan refused: %s\n", status.message.c_str());
      return 1;
    }
    const double y0 = sim.linkInWorld(robot.root()).translation().y(), t0 = sim.timeNs() * 1e-9;
    const auto wall0 = std::chrono::steady_clock::now();
    do {
      if (sim.frameDue()) {
        for (int side = 0; side < 2; ++side) renderer.render(sim.linkInWorld(eye[side]), camera, image.data());
        sim.frameTaken();
      }
      walking.update(sim.walkingSensors(), &q);
      sim.setTargets(q);
      sim.step();
    } while (walking.state() == WalkingState::kWalking || walking.state() == WalkingState::kStopping);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double sim_s = sim.timeNs() * 1e-9 - t0;
    const double walked = sim.linkInWorld(robot.root()).translation().y() - y0;
    if (walking.state() == WalkingState::kFallen) std::printf("fell: %s\n", walking.fallReason().c_str());
    std::printf("%8.3f %8.3f %10.2f %10.2f %8.2f %10.3f\n", stride, duration, sim_s, wall, sim_s / wall,
                walked / sim_s);
  }
  return 0;
}
