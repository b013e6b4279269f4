// Simulator timing (issue 3; not a test): the humanoid standing in the miniature city.
//   (a) physics steps/s, the robot standing, its servos holding the zero posture;
//   (b) stereo pairs/s at 320x240 and 640x480, rendered from the robot's stereo optical
//       frames while it sways its head (poses recorded from the simulation beforehand);
//   (c) the real-time factor of the loop as sim_node runs it (SimRos::advance): physics at
//       1 kHz, a stereo pair whenever frameDue() (every 0.1 s of sim time), at both sizes.
// Every figure is the median, min and max over --repetitions runs. Wall-clock times come from
// steady_clock; "cpu" is the process's CPU time (llvmpipe rasterises on its own threads, so
// the calling thread's CPU time would miss most of a frame). In (c), "sim s / process cpu s"
// is the real-time factor the loop would have had on cores of its own as long as it keeps
// about one core busy (process cpu / wall near 1), which it does: it is robust to other
// processes sharing the machine, where the wall-clock factor is not.
//   devel/lib/ode_humanoid_sim/sim_bench [--urdf FILE] [--world FILE] [--repetitions N]
//       [--physics-seconds S] [--pairs N] [--loop-seconds S] [--hfov RAD] [--seed N]
//       [--sizes WxH,WxH]
// ROS is not needed (the ROS-free core only); the node itself: scripts/sim_node_bench.sh.
#include <GL/osmesa.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ode_humanoid_sim/renderer.h"
#include "ode_humanoid_sim/robot_model.h"
#include "ode_humanoid_sim/simulator.h"
#include "ode_humanoid_sim/world_model.h"

using namespace ode_humanoid_sim;

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double processCpu() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Stats {
  double median = 0, min = 0, max = 0;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  Stats s;
  s.min = v.front();
  s.max = v.back();
  const size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return s;
}

// "median (min-max, spread ±x %)" with `digits` decimals.
std::string show(const std::vector<double>& v, int digits) {
  const Stats s = stats(v);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.*f (min %.*f, max %.*f, ±%.1f %%)", digits, s.median, digits,
                s.min, digits, s.max, s.median > 0 ? 50.0 * (s.max - s.min) / s.median : 0.0);
  return buf;
}

struct Options {
  std::string urdf = HUMANOID_URDF;
  std::string world = CITY_WORLD;
  int repetitions = 5;
  double physics_seconds = 5.0;  // sim time per repetition of (a)
  int pairs = 200;               // stereo pairs per repetition of (b)
  double loop_seconds = 20.0;    // sim time per repetition of (c)
  double hfov = 1.0472;          // sim_node's default
  int seed = 1;
  std::vector<std::pair<int, int>> sizes{{320, 240}, {640, 480}};
};

// Where the issue puts the robot: street x = 0, at (0, 0.5), heading north.
SimulatorOptions simulatorOptions(const Options& o) {
  SimulatorOptions s;
  s.physics.step = 0.001;
  s.camera_rate = 10.0;
  s.physics.solver_seed = static_cast<unsigned long>(o.seed);
  s.imu_seed = streamSeed(static_cast<unsigned>(o.seed), NoiseStream::kImu);  // as sim_node draws it
  s.start_x = 0.0;
  s.start_y = 0.5;
  s.start_yaw = M_PI / 2;
  return s;
}

// Head sway: yaw +-0.6 rad at 0.2 Hz, pitch +-0.2 rad at 0.33 Hz (well inside the limits and
// the servos' speed), everything else at zero. Set every 10 ms of sim time, as a 100 Hz
// controller would.
class HeadSway {
 public:
  explicit HeadSway(const RobotModel& model)
      : q_(model.joints().size(), 0.0),
        yaw_(model.jointIndex("head_yaw")),
        pitch_(model.jointIndex("head_pitch")) {
    if (yaw_ < 0 || pitch_ < 0) throw ModelError(model.name(), "no head_yaw / head_pitch joint");
  }
  void apply(Simulator& sim) {
    const int64_t t_ns = sim.timeNs();
    if (t_ns % 10'000'000 != 0) return;
    const double t = t_ns * 1e-9;
    q_[yaw_] = 0.6 * std::sin(2 * M_PI * 0.2 * t);
    q_[pitch_] = 0.2 * std::sin(2 * M_PI * 0.33 * t);
    sim.setTargets(q_);
  }

 private:
  std::vector<double> q_;
  int yaw_, pitch_;
};

struct Setup {
  RobotModel robot;
  WorldModel world;
  int optical[2];
};

// The robot is standing if its base stayed within 1 cm of where it started and both soles
// carry its weight.
struct Standing {
  double base_drop = 0, sole_load = 0;  // m, fraction of m g
  bool ok() const { return std::abs(base_drop) < 0.01 && sole_load > 0.9 && sole_load < 1.1; }
};

Standing standing(const Simulator& sim, double z0) {
  Standing s;
  s.base_drop = z0 - sim.linkInWorld(sim.model().root()).translation().z();
  s.sole_load = (sim.soleForce(0) + sim.soleForce(1)) / (sim.robot().mass() * 9.81);
  return s;
}

// (a) Physics steps/s standing.
void benchPhysics(const Setup& setup, const Options& o) {
  const int steps = static_cast<int>(std::lround(o.physics_seconds * 1000));
  std::vector<double> rate, us, cpu_us;
  Standing last;
  for (int r = 0; r < o.repetitions; ++r) {
    Simulator sim(setup.robot, setup.world.staticBoxes(), simulatorOptions(o));
    const double z0 = sim.linkInWorld(sim.model().root()).translation().z();
    for (int i = 0; i < 200; ++i) sim.step();  // 0.2 s to settle onto the ground, untimed
    const double c0 = processCpu();
    const auto t0 = Clock::now();
    for (int i = 0; i < steps; ++i) sim.step();
    const double wall = seconds(t0, Clock::now()), cpu = processCpu() - c0;
    rate.push_back(steps / wall);
    us.push_back(1e6 * wall / steps);
    cpu_us.push_back(1e6 * cpu / steps);
    last = standing(sim, z0);
    if (!last.ok())
      std::printf("  WARNING: repetition %d: the robot is not standing (base dropped %.4f m, soles carry %.2f m g)\n",
                  r, last.base_drop, last.sole_load);
  }
  std::printf("(a) physics, standing, %d steps (%.1f s sim) x %d repetitions\n", steps,
              o.physics_seconds, o.repetitions);
  std::printf("    steps/s       %s\n", show(rate, 0).c_str());
  std::printf("    us/step wall  %s\n", show(us, 1).c_str());
  std::printf("    us/step cpu   %s\n", show(cpu_us, 1).c_str());
  std::printf("    standing: base %.1f mm below its start, soles carry %.3f m g (last repetition)\n",
              1e3 * last.base_drop, last.sole_load);
}

// The stereo optical poses of `pairs` frames (one every 0.1 s) of the robot swaying its head.
std::vector<std::array<Eigen::Isometry3d, 2>> recordPoses(const Setup& setup, const Options& o,
                                                          double* yaw_range) {
  Simulator sim(setup.robot, setup.world.staticBoxes(), simulatorOptions(o));
  HeadSway sway(setup.robot);
  std::vector<std::array<Eigen::Isometry3d, 2>> poses;
  double lo = 1e9, hi = -1e9;
  while (static_cast<int>(poses.size()) < o.pairs) {
    if (sim.frameDue()) {
      poses.push_back({sim.linkInWorld(setup.optical[0]), sim.linkInWorld(setup.optical[1])});
      const Eigen::Vector3d z = poses.back()[0].linear().col(2);
      const double yaw = std::atan2(z.y(), z.x());
      lo = std::min(lo, yaw);
      hi = std::max(hi, yaw);
      sim.frameTaken();
    }
    sway.apply(sim);
    sim.step();
  }
  *yaw_range = hi - lo;
  return poses;
}

std::string glRenderer() {
  using GetString = const unsigned char* (*)(unsigned);
  const auto get = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
  const unsigned char* s = get ? get(0x1F01 /* GL_RENDERER */) : nullptr;
  return s ? reinterpret_cast<const char*>(s) : "?";
}

// (b) Stereo pairs/s.
void benchRendering(const Setup& setup, const Options& o) {
  double yaw_range = 0;
  const auto poses = recordPoses(setup, o, &yaw_range);
  std::printf("(b) stereo pairs, %d pairs (%.1f s of head sway, gaze yaw range %.2f rad) x %d repetitions\n",
              o.pairs, 0.1 * o.pairs, yaw_range, o.repetitions);
  for (const auto& [w, h] : o.sizes) {
    const PinholeCamera camera = PinholeCamera::fromHorizontalFov(w, h, o.hfov);
    Renderer renderer(w, h);
    const auto s0 = Clock::now();
    renderer.setScene(setup.world.scene());
    const double upload = seconds(s0, Clock::now());
    std::vector<uint8_t> left(3 * w * h), right(3 * w * h), previous(3 * w * h);
    for (int i = 0; i < 10; ++i) {  // warm-up: shader variants, texture residency
      renderer.render(poses[i % poses.size()][0], camera, left.data());
      renderer.render(poses[i % poses.size()][1], camera, right.data());
    }
    std::vector<double> rate, ms, cpu_ms;
    int changed = 0;
    for (int r = 0; r < o.repetitions; ++r) {
      double wall = 0, cpu = 0;
      for (size_t p = 0; p < poses.size(); ++p) {
        const double c0 = processCpu();
        const auto t0 = Clock::now();
        renderer.render(poses[p][0], camera, left.data());
        renderer.render(poses[p][1], camera, right.data());
        wall += seconds(t0, Clock::now());
        cpu += processCpu() - c0;
        if (r == 0) {  // untimed: do the views change from pair to pair?
          if (p > 0 && std::memcmp(left.data(), previous.data(), left.size()) != 0) ++changed;
          previous.swap(left);
        }
      }
      rate.push_back(poses.size() / wall);
      ms.push_back(1e3 * wall / poses.size());
      cpu_ms.push_back(1e3 * cpu / poses.size());
    }
    std::printf("    %dx%d (%zu boxes, %zu triangles, setScene %.0f ms, %s; %d of %zu consecutive left images differ)\n",
                w, h, renderer.boxCount(), renderer.triangleCount(), 1e3 * upload, glRenderer().c_str(),
                changed, poses.size() - 1);
    std::printf("      pairs/s       %s\n", show(rate, 1).c_str());
    std::printf("      ms/pair wall  %s\n", show(ms, 2).c_str());
    std::printf("      ms/pair cpu   %s\n", show(cpu_ms, 2).c_str());
  }
}

// (c) The node's loop without ROS: SimRos::advance() renders the pair when a frame is due
// (before the step), then steps the physics.
void benchLoop(const Setup& setup, const Options& o) {
  const int64_t end_ns = std::llround(o.loop_seconds * 1e9);
  std::printf("(c) loop as sim_node runs it: physics 1 kHz, stereo pair every 0.1 s sim, %.0f s sim x %d repetitions\n",
              o.loop_seconds, o.repetitions);
  for (const auto& [w, h] : o.sizes) {
    const PinholeCamera camera = PinholeCamera::fromHorizontalFov(w, h, o.hfov);
    Renderer renderer(w, h);
    renderer.setScene(setup.world.scene());
    std::vector<uint8_t> left(3 * w * h), right(3 * w * h);
    renderer.render(Eigen::Isometry3d::Identity(), camera, left.data());  // warm-up
    std::vector<double> rtf, rtf_cpu, phys_ms, render_ms, rest_ms, cpu_share, rtf_bound;
    int frames = 0;
    Standing last;
    for (int r = 0; r < o.repetitions; ++r) {
      Simulator sim(setup.robot, setup.world.staticBoxes(), simulatorOptions(o));
      const double z0 = sim.linkInWorld(sim.model().root()).translation().z();
      HeadSway sway(setup.robot);
      double in_render = 0, in_physics = 0;
      frames = 0;
      const double c0 = processCpu();
      const auto t0 = Clock::now();
      while (sim.timeNs() < end_ns) {
        if (sim.frameDue()) {
          const auto a = Clock::now();
          renderer.render(sim.linkInWorld(setup.optical[0]), camera, left.data());
          renderer.render(sim.linkInWorld(setup.optical[1]), camera, right.data());
          in_render += seconds(a, Clock::now());
          sim.frameTaken();
          ++frames;
        }
        sway.apply(sim);
        const auto b = Clock::now();
        sim.step();
        in_physics += seconds(b, Clock::now());
      }
      const double wall = seconds(t0, Clock::now()), cpu = processCpu() - c0;
      const double sim_s = sim.timeNs() * 1e-9;
      rtf.push_back(sim_s / wall);
      rtf_cpu.push_back(sim_s / cpu);
      // Per 0.1 s of sim time (one frame period: 100 steps + 1 pair).
      const double per = 1e3 / (sim_s * 10);
      phys_ms.push_back(in_physics * per);
      render_ms.push_back(in_render * per);
      rest_ms.push_back((wall - in_physics - in_render) * per);
      cpu_share.push_back(cpu / wall);
      // With physics and rendering overlapped on two threads, the slower of the two bounds it.
      rtf_bound.push_back(sim_s / std::max(in_physics, in_render));
      last = standing(sim, z0);
      if (!last.ok())
        std::printf("  WARNING: repetition %d: the robot is not standing (base dropped %.4f m, soles carry %.2f m g)\n",
                    r, last.base_drop, last.sole_load);
    }
    std::printf("    %dx%d (%d pairs per run)\n", w, h, frames);
    std::printf("      real-time factor             %s\n", show(rtf, 2).c_str());
    std::printf("      sim s / process cpu s        %s (time other processes took the core left out)\n",
                show(rtf_cpu, 2).c_str());
    std::printf("      per 0.1 s sim: physics ms    %s\n", show(phys_ms, 2).c_str());
    std::printf("                     stereo ms     %s\n", show(render_ms, 2).c_str());
    std::printf("                     the rest ms   %s\n", show(rest_ms, 3).c_str());
    std::printf("      process cpu / wall           %s\n", show(cpu_share, 2).c_str());
    std::printf("      bound if physics || stereo   %s (sim / max(physics, stereo); not measured)\n",
                show(rtf_bound, 2).c_str());
  }
}

bool parseSizes(const std::string& text, std::vector<std::pair<int, int>>* out) {
  out->clear();
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    int w = 0, h = 0;
    if (std::sscanf(item.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0) return false;
    out->emplace_back(w, h);
  }
  return !out->empty();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const char* usage =
      "usage: sim_bench [--urdf FILE] [--world FILE] [--repetitions N] [--physics-seconds S]\n"
      "                 [--pairs N] [--loop-seconds S] [--hfov RAD] [--seed N] [--sizes WxH,WxH]\n";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::cout << usage;
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "sim_bench: " << arg << " needs a value\n" << usage;
      return 2;
    }
    const std::string value = argv[++i];
    if (arg == "--urdf") o.urdf = value;
    else if (arg == "--world") o.world = value;
    else if (arg == "--repetitions") o.repetitions = std::atoi(value.c_str());
    else if (arg == "--physics-seconds") o.physics_seconds = std::atof(value.c_str());
    else if (arg == "--pairs") o.pairs = std::atoi(value.c_str());
    else if (arg == "--loop-seconds") o.loop_seconds = std::atof(value.c_str());
    else if (arg == "--hfov") o.hfov = std::atof(value.c_str());
    else if (arg == "--seed") o.seed = std::atoi(value.c_str());
    else if (arg == "--sizes") {
      if (!parseSizes(value, &o.sizes)) {
        std::cerr << "sim_bench: --sizes wants WxH[,WxH...], got " << value << "\n";
        return 2;
      }
    } else {
      std::cerr << "sim_bench: unknown option " << arg << "\n" << usage;
      return 2;
    }
  }
  if (o.repetitions < 1 || !(o.physics_seconds > 0) || o.pairs < 2 || !(o.loop_seconds > 0) ||
      !(o.hfov > 0 && o.hfov < 3)) {
    std::cerr << "sim_bench: repetitions >= 1, pairs >= 2, seconds > 0, 0 < hfov < 3\n" << usage;
    return 2;
  }
  try {
    Setup setup{RobotModel::fromUrdfFile(o.urdf), WorldModel::fromSdfFile(o.world), {-1, -1}};
    for (int side = 0; side < 2; ++side) {
      const std::string link = std::string("stereo_") + (side ? "right" : "left") + "_optical_frame";
      setup.optical[side] = setup.robot.linkIndex(link);
      if (setup.optical[side] < 0) throw ModelError(o.urdf, "no link " + link);
    }
    {
      Simulator probe(setup.robot, setup.world.staticBoxes(), simulatorOptions(o));
      const char* lp = std::getenv("LP_NUM_THREADS");
      std::printf("sim_bench: robot %s (%zu links, %zu ODE bodies, %zu ODE joints, %.2f kg) at (0, 0.5) heading north;\n"
                  "           world %s (%zu visual boxes, %zu collision boxes); ODE quick-step %d iterations, 1 ms;\n"
                  "           hfov %.4f rad; LP_NUM_THREADS=%s\n",
                  setup.robot.name().c_str(), setup.robot.links().size(), probe.robot().bodyCount(),
                  probe.robot().odeJointCount(), probe.robot().mass(), o.world.c_str(),
                  setup.world.scene().boxes.size(), setup.world.staticBoxes().size(),
                  simulatorOptions(o).physics.solver_iterations, o.hfov, lp ? lp : "(unset)");
    }
    benchPhysics(setup, o);
    benchRendering(setup, o);
    benchLoop(setup, o);
  } catch (const std::exception& e) {
    std::cerr << "sim_bench: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
