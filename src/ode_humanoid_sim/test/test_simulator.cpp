// The simulation loop: time, camera schedule, lock-step, determinism, odometry.
#include <gtest/gtest.h>

#include <cmath>

#include "ode_humanoid_sim/simulator.h"
#include "test_util.h"

namespace ode_humanoid_sim {
namespace {

TEST(LockStep, HoldsUntilEveryConsumerAcknowledges) {
  LockStep lock({"anchoring", "octomap"});
  EXPECT_FALSE(lock.holding());  // nothing sent yet
  lock.frameSent(100);
  EXPECT_TRUE(lock.holding());
  lock.acknowledge("anchoring", 100);
  EXPECT_EQ(lock.waitingFor(), std::vector<std::string>{"octomap"});
  lock.acknowledge("octomap", 50);  // an older frame does not count
  EXPECT_TRUE(lock.holding());
  lock.acknowledge("stranger", 100);
  EXPECT_TRUE(lock.holding());
  lock.acknowledge("octomap", 100);
  EXPECT_FALSE(lock.holding());
  EXPECT_FALSE(LockStep().holding());
}

TEST(Simulator, CameraFramesComeAtTheirSimTimeRate) {
  SimulatorOptions options;
  options.camera_rate = 10.0;
  Simulator sim(humanoid(), {}, options);
  int frames = 0;
  for (int i = 0; i < 1000; ++i) {  // one second at 1 kHz
    if (sim.frameDue()) {
      ++frames;
      EXPECT_EQ(sim.timeNs() % 100000000, 0) << sim.timeNs();
      sim.frameTaken();
    }
    ASSERT_TRUE(sim.step());
  }
  EXPECT_EQ(sim.timeNs(), 1000000000);
  EXPECT_EQ(frames, 10);  // t = 0, 0.1, ..., 0.9
}

TEST(Simulator, LockStepStopsTimeUntilTheFrameIsAcknowledged) {
  SimulatorOptions options;
  options.lock_step_consumers = {"anchoring"};
  Simulator sim(humanoid(), {}, options);
  ASSERT_TRUE(sim.frameDue());
  sim.frameTaken();
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(sim.step());
  EXPECT_EQ(sim.timeNs(), 0);
  sim.lockStep().acknowledge("anchoring", 0);
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(sim.timeNs(), 1000000);
}

std::vector<double> runScripted(unsigned seed) {
  SimulatorOptions options;
  options.odometry.seed = seed;
  Simulator sim(humanoid(), {}, options);
  std::vector<double> q(humanoid().joints().size(), 0.0);
  for (int i = 0; i < 1500; ++i) {
    // Sway the arms and squat a little: contacts and servos all working.
    const double s = std::sin(i * 0.004);
    q[humanoid().jointIndex("l_shoulder_pitch")] = s;
    q[humanoid().jointIndex("r_shoulder_pitch")] = -s;
    for (const char* side : {"l_", "r_"}) {
      q[humanoid().jointIndex(std::string(side) + "hip_pitch")] = -0.2 * (1 - std::cos(i * 0.004));
      q[humanoid().jointIndex(std::string(side) + "knee")] = 0.4 * (1 - std::cos(i * 0.004));
      q[humanoid().jointIndex(std::string(side) + "ankle_pitch")] = -0.2 * (1 - std::cos(i * 0.004));
    }
    sim.setTargets(q);
    sim.step();
  }
  std::vector<double> state = sim.robot().positions();
  const Eigen::Isometry3d base = sim.linkInWorld(humanoid().root());
  state.insert(state.end(), base.translation().data(), base.translation().data() + 3);
  return state;
}

TEST(Simulator, SameInputsGiveBitIdenticalRuns) {
  const std::vector<double> a = runScripted(7), b = runScripted(7);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;  // exact, not near
}

TEST(Simulator, PlacesTheRobotStandingWhereAsked) {
  Simulator sim(humanoid(), {}, {});
  sim.place(2.0, -1.0, M_PI / 2);
  for (int i = 0; i < 500; ++i) sim.step();
  const Eigen::Isometry3d sole = sim.linkInWorld(humanoid().linkIndex("l_sole"));
  const Eigen::Isometry3d r_sole = sim.linkInWorld(humanoid().linkIndex("r_sole"));
  const Eigen::Vector3d middle = 0.5 * (sole.translation() + r_sole.translation());
  EXPECT_NEAR(middle.x(), 2.0, 0.005);
  EXPECT_NEAR(middle.y(), -1.0, 0.005);
  EXPECT_NEAR(sole.translation().z(), 0.0, 0.003);
  const Eigen::Vector3d heading = sim.linkInWorld(humanoid().root()).linear().col(0);
  EXPECT_NEAR(std::atan2(heading.y(), heading.x()), M_PI / 2, 0.01);
  // Standing: both feet carry the weight, odometry has not moved.
  EXPECT_GT(sim.soleForce(0), 15.0);
  EXPECT_GT(sim.soleForce(1), 15.0);
  EXPECT_LT(sim.baseInOdom().translation().head<2>().norm(), 0.005);
}

TEST(Simulator, StaticBoxesStopTheRobot) {
  // A wall right in front of the robot's chest: leaning forward, it rests against it.
  WorldBox wall;
  wall.pose.translation() = Eigen::Vector3d(0.12, 0, 0.5);
  wall.size = Eigen::Vector3d(0.05, 1.0, 1.0);
  Simulator sim(humanoid(), {wall}, {});
  std::vector<double> q(humanoid().joints().size(), 0.0);
  for (const char* j : {"l_ankle_pitch", "r_ankle_pitch"}) q[humanoid().jointIndex(j)] = 0.5;
  sim.setTargets(q);
  for (int i = 0; i < 2000; ++i) sim.step();
  double front = -1e9;
  for (size_t l = 0; l < humanoid().links().size(); ++l)
    front = std::max(front, sim.linkInWorld(static_cast<int>(l)).translation().x());
  EXPECT_LT(front, 0.12 - 0.025 + 0.005);  // nothing went through the wall's face
}

TEST(KinematicOdometry, FollowsTheStanceSoleAndDriftsBySeed) {
  const RobotModel& m = humanoid();
  std::vector<double> q(m.joints().size(), 0.0);
  OdometryOptions exact;
  exact.step_scale_sigma = exact.step_yaw_sigma = 0.0;
  KinematicOdometry odom(m, q, exact);
  const double base_height = odom.baseInOdom().translation().z();
  EXPECT_NEAR(base_height, 0.249, 1e-9);
  // Both feet flat, the robot leans forward stiffly by 0.2 rad at the ankles: the base,
  // 0.203 m above the ankle axes, moves forward by 0.203 sin(0.2).
  q[m.jointIndex("l_ankle_pitch")] = q[m.jointIndex("r_ankle_pitch")] = -0.2;
  odom.update(q, 40.0, 0.0);
  EXPECT_NEAR(odom.baseInOdom().translation().x(), 0.203 * std::sin(0.2), 1e-9);
  EXPECT_NEAR(odom.baseInOdom().translation().z(), 0.046 + 0.203 * std::cos(0.2), 1e-9);
  EXPECT_EQ(odom.stanceChanges(), 0);
  // Both feet loaded: the stance stays. Then the left foot lifts: the stance changes to the
  // right one, and the base stays where it is.
  odom.update(q, 20.0, 25.0);
  EXPECT_EQ(odom.stanceChanges(), 0);
  const Eigen::Vector3d before = odom.baseInOdom().translation();
  odom.update(q, 2.0, 40.0);
  EXPECT_EQ(odom.stanceSide(), 1);
  EXPECT_EQ(odom.stanceChanges(), 1);
  EXPECT_LT((odom.baseInOdom().translation() - before).norm(), 1e-9);

  const auto walk = [&](unsigned seed) {
    OdometryOptions noisy;
    noisy.seed = seed;
    KinematicOdometry o(m, std::vector<double>(m.joints().size(), 0.0), noisy);
    std::vector<double> p(m.joints().size(), 0.0);
    for (int k = 0; k < 20; ++k) {  // alternate stance twenty times
      o.update(p, k % 2 ? 40.0 : 0.0, k % 2 ? 0.0 : 40.0);
    }
    return o.baseInOdom();
  };
  EXPECT_TRUE(walk(3).isApprox(walk(3), 0.0));
  EXPECT_FALSE(walk(3).isApprox(walk(4), 1e-9));
}

}  // namespace
}  // namespace ode_humanoid_sim
