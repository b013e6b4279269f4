// The simulation loop: time, camera schedule, lock-step, determinism, sensors, odometry.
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

TEST(LockStep, AGoneConsumerIsNotWaitedForUntilItAcknowledgesAgain) {
  LockStep lock({"anchoring", "octomap"});
  lock.frameSent(100);
  lock.acknowledge("anchoring", 100);
  lock.gone("octomap");  // its node died holding frame 100
  EXPECT_FALSE(lock.present("octomap"));
  EXPECT_FALSE(lock.holding());
  lock.frameSent(200);
  EXPECT_EQ(lock.waitingFor(), std::vector<std::string>{"anchoring"});
  lock.acknowledge("anchoring", 200);
  lock.frameSent(300);
  lock.acknowledge("octomap", 300);  // respawned, it took frame 300
  EXPECT_TRUE(lock.present("octomap"));
  EXPECT_EQ(lock.waitingFor(), std::vector<std::string>{"anchoring"});
  lock.acknowledge("anchoring", 300);
  lock.frameSent(400);
  EXPECT_EQ(lock.waitingFor(), (std::vector<std::string>{"anchoring", "octomap"}));
  lock.gone("stranger");
  EXPECT_FALSE(lock.present("stranger"));
}

TEST(LockStep, AnAcknowledgementOfAFrameNotSentIsRefused) {
  LockStep lock({"anchoring"});
  lock.frameSent(100);
  EXPECT_FALSE(lock.acknowledge("anchoring", 200'000'000'000));  // 200 s ahead: garbage
  EXPECT_TRUE(lock.holding());
  EXPECT_FALSE(lock.acknowledge("stranger", 100));
  EXPECT_TRUE(lock.acknowledge("anchoring", 100));
  EXPECT_FALSE(lock.holding());
  lock.frameSent(200);
  EXPECT_EQ(lock.waitingFor(), std::vector<std::string>{"anchoring"});  // the refused one did not count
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

TEST(Simulator, OverlappedLockStepStepsOnToTheNextFrameOnly) {
  SimulatorOptions options;
  options.lock_step_consumers = {"anchoring"};
  options.lock_step_overlap = true;
  Simulator sim(humanoid(), {}, options);
  ASSERT_TRUE(sim.frameDue());
  sim.frameTaken();
  int steps = 0;
  while (sim.step()) ++steps;
  EXPECT_EQ(steps, 100) << "the frame period of physics, unacknowledged";
  EXPECT_EQ(sim.timeNs(), 100000000);
  EXPECT_TRUE(sim.frameDue());
  EXPECT_FALSE(sim.step()) << "held at the next frame";
  sim.lockStep().acknowledge("anchoring", 0);
  sim.frameTaken();
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(sim.timeNs(), 101000000);
}

std::vector<double> runScripted(unsigned seed) {
  SimulatorOptions options;
  options.imu_seed = seed;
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

// The whole-body centre of mass of the robot as it is (ground truth), on the ground.
Eigen::Vector2d trueCom(const Simulator& sim) {
  const RobotModel& m = sim.model();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t l = 0; l < m.links().size(); ++l)
    sum += m.links()[l].mass * (sim.linkInWorld(static_cast<int>(l)) * m.links()[l].com);
  return (sum / m.totalMass()).head<2>();
}

// Both feet's centre of pressure in the world, from their sensors.
Eigen::Vector2d sensedCop(const Simulator& sim) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0;
  for (int side = 0; side < 2; ++side) {
    const FootWrench w = sim.footWrench(side);
    const Eigen::Isometry3d sole = sim.linkInWorld(sim.model().linkIndex(side == 0 ? "l_sole" : "r_sole"));
    sum += w.force.z() * (sole * Eigen::Vector3d(w.cop.x(), w.cop.y(), 0)).head<2>();
    weight += w.force.z();
  }
  return sum / weight;
}

// The feet's force-torque sensors (from the ankle joints' constraint wrench) against the
// ground's contact forces on the feet and the robot's weight; standing still, their centre of
// pressure is under the centre of mass, upright and leaning.
TEST(Simulator, FootSensorsWeighTheRobotAndFindItsCentreOfMass) {
  Simulator sim(humanoid(), {}, {});
  for (int i = 0; i < 500; ++i) sim.step();
  const double weight = humanoid().totalMass() * 9.81;
  double sum = 0;
  for (int side = 0; side < 2; ++side) {
    const FootWrench w = sim.footWrench(side);
    EXPECT_NEAR(w.force.z(), sim.soleForce(side), 0.05 * sim.soleForce(side)) << "side " << side;
    sum += w.force.z();
    // Inside the foot outline of config/step_limits.yaml: 0.16 m x 0.09 m, centred 0.02 m ahead.
    EXPECT_GT(w.cop.x(), 0.02 - 0.08);
    EXPECT_LT(w.cop.x(), 0.02 + 0.08);
    EXPECT_LT(std::abs(w.cop.y()), 0.045);
  }
  EXPECT_NEAR(sum, weight, 0.03 * weight);
  // The constraint forces jitter from step to step by a few mm of CoP: their mean over 0.2 s.
  const auto meanCop = [&] {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int i = 0; i < 200; ++i) {
      sim.step();
      mean += sensedCop(sim) / 200;
    }
    return mean;
  };
  const Eigen::Vector2d upright = trueCom(sim);
  EXPECT_LT((meanCop() - trueCom(sim)).norm(), 0.003);
  std::vector<double> q(humanoid().joints().size(), 0.0);
  for (const char* j : {"l_ankle_pitch", "r_ankle_pitch"}) q[humanoid().jointIndex(j)] = 0.05;
  sim.setTargets(q);
  for (int i = 0; i < 1500; ++i) sim.step();
  ASSERT_GT((trueCom(sim) - upright).norm(), 0.005);  // it leans (backwards)
  EXPECT_LT((meanCop() - trueCom(sim)).norm(), 0.003);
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

// The robot's odometry, from its encoders, foot force sensors and IMU only, against the ground
// truth seen from where it started: standing (the state estimator calibrating), then
// squatting, swaying the arms and leaning forward at the ankles.
TEST(Simulator, OdometryFromTheRobotsSensorsFollowsASquatAndALean) {
  Simulator sim(humanoid(), {}, {});
  const auto error = [&] {
    const Eigen::Isometry3d truth = sim.baseTruthInOdom(), odom = sim.baseInOdom();
    return std::make_pair((odom.translation() - truth.translation()).norm(),
                          Eigen::AngleAxisd(odom.linear().transpose() * truth.linear()).angle());
  };
  // Calibrated, the estimate starts from the legs' tilt (the soles taken as flat) and the
  // accelerometer pulls it to gravity's (kp 0.3/s): three seconds on.
  while (!sim.estimator().ready()) sim.step();
  for (int i = 0; i < 3000; ++i) sim.step();
  EXPECT_LT(error().first, 0.002);
  EXPECT_LT(error().second, 0.005);
  const double standing_height = sim.baseInOdom().translation().z();
  std::vector<double> q(humanoid().joints().size(), 0.0);
  for (int i = 0; i < 1500; ++i) {
    const double s = 0.5 * (1 - std::cos(i * M_PI / 1500));  // 0 -> 1
    q[humanoid().jointIndex("l_shoulder_pitch")] = -s;
    q[humanoid().jointIndex("r_shoulder_pitch")] = s;
    for (const char* side : {"l_", "r_"}) {
      q[humanoid().jointIndex(std::string(side) + "hip_pitch")] = -0.3 * s;
      q[humanoid().jointIndex(std::string(side) + "knee")] = 0.6 * s;
      q[humanoid().jointIndex(std::string(side) + "ankle_pitch")] = -0.25 * s;  // knees forward, torso leaning
    }
    sim.setTargets(q);
    sim.step();
  }
  for (int i = 0; i < 500; ++i) sim.step();
  ASSERT_LT(sim.baseInOdom().translation().z(), standing_height - 0.005);  // it did squat
  EXPECT_LT(error().first, 0.003);
  EXPECT_LT(error().second, 0.01);
  EXPECT_EQ(sim.estimator().legs().stanceChanges(), 0);  // both feet on the ground throughout
}

}  // namespace
}  // namespace ode_humanoid_sim
