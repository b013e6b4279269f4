// The joint encoders and foot force-torque sensors: quantised positions within half a count
// plus their noise, the force noise per axis, the centre of pressure from the noisy wrench, and
// in the simulator: the readings seeded, repeatable, and near the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "ode_humanoid_sim/joint_sensors.h"
#include "ode_humanoid_sim/simulator.h"
#include "test_util.h"

namespace ode_humanoid_sim {
namespace {

constexpr double kCount = 2 * M_PI / 4096;  // rad: one count of the default encoder

JointSensorOptions exact() {
  JointSensorOptions o;
  o.encoder_counts = 0;
  o.encoder_noise = o.force_noise = o.torque_noise = 0;
  return o;
}

TEST(JointSensorModel, EncodersWithoutNoiseRoundToTheNearestCount) {
  JointSensorOptions o = exact();
  o.encoder_counts = 4096;
  JointSensorModel sensors(o);
  const std::vector<double> q = {0.0, 0.3 * kCount, 0.7 * kCount, -2.4 * kCount, 1.234, 0.0105};
  const std::vector<bool> prismatic = {false, false, false, false, false, true};
  const std::vector<double> r = sensors.encoders(q, prismatic);
  EXPECT_DOUBLE_EQ(r[0], 0.0);
  EXPECT_DOUBLE_EQ(r[1], 0.0);
  EXPECT_DOUBLE_EQ(r[2], kCount);
  EXPECT_DOUBLE_EQ(r[3], -2 * kCount);
  EXPECT_LE(std::abs(r[4] - 1.234), kCount / 2 + 1e-12);
  EXPECT_NEAR(std::remainder(r[4], kCount), 0.0, 1e-9) << "a whole number of counts";
  EXPECT_NEAR(r[5], std::round(0.0105 * 4096) / 4096, 1e-12) << "a prismatic joint counts metres";
}

TEST(JointSensorModel, EncoderNoiseIsAboutItsSigmaAndSeeded) {
  JointSensorOptions o = exact();
  o.encoder_counts = 4096;
  o.encoder_noise = 2.0;  // counts: quantisation (1/sqrt(12) count) adds little to this
  JointSensorModel a(o, 3), b(o, 3), c(o, 4);
  const std::vector<double> q(2000, 0.5);
  const std::vector<bool> prismatic(q.size(), false);
  const std::vector<double> ra = a.encoders(q, prismatic), rb = b.encoders(q, prismatic), rc = c.encoders(q, prismatic);
  EXPECT_EQ(ra, rb) << "the same seed";
  EXPECT_NE(ra, rc) << "another seed";
  double sq = 0;
  for (double r : ra) sq += (r - 0.5) * (r - 0.5);
  const double sigma = std::sqrt(sq / ra.size()) / kCount;
  EXPECT_NEAR(sigma, std::sqrt(4.0 + 1.0 / 12), 0.15);
}

TEST(JointSensorModel, FootSensorAddsNoiseToTheForceAndTheCentreOfPressureFollowsTheTorque) {
  JointSensorOptions o = exact();
  o.force_noise = 0.5;
  o.torque_noise = 0.01;
  JointSensorModel sensors(o, 7);
  FootWrench truth;
  truth.force = Eigen::Vector3d(1.0, -2.0, 25.0);
  truth.cop = Eigen::Vector2d(0.02, -0.01);
  double fx = 0, fx2 = 0, cop_x2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const FootWrench w = sensors.footSensor(truth);
    fx += w.force.x() - truth.force.x();
    fx2 += (w.force.x() - truth.force.x()) * (w.force.x() - truth.force.x());
    cop_x2 += (w.cop.x() - truth.cop.x()) * (w.cop.x() - truth.cop.x());
  }
  EXPECT_NEAR(fx / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(fx2 / n), 0.5, 0.05);
  // The centre of pressure moves by the torque's noise over the force (0.4 mm) and by the force's
  // noise times the lever (0.02 m x 0.5 / 25 N = 0.4 mm): about 0.57 mm in all.
  EXPECT_NEAR(std::sqrt(cop_x2 / n), std::hypot(0.01 / 25, 0.02 * 0.5 / 25), 1.5e-4);
  // An unloaded foot: no centre of pressure.
  FootWrench lifted;
  lifted.force = Eigen::Vector3d(0, 0, 0.2);
  lifted.cop = Eigen::Vector2d(0.03, 0.01);
  JointSensorModel quiet(exact());
  EXPECT_EQ(quiet.footSensor(lifted).cop, Eigen::Vector2d::Zero());
  EXPECT_EQ(quiet.footSensor(truth).cop, truth.cop) << "without noise, the truth";
}

TEST(JointSensorModel, RefusesNegativeFigures) {
  JointSensorOptions o;
  o.encoder_counts = -1;
  EXPECT_THROW(JointSensorModel{o}, std::invalid_argument);
  o = JointSensorOptions{};
  o.force_noise = -0.1;
  EXPECT_THROW(JointSensorModel{o}, std::invalid_argument);
}

// The simulated robot standing: every encoder within half a count plus four sigmas of its joint,
// each foot's force within four sigmas of the true wrench, and reset() reading the same again.
TEST(SimulatedJointSensors, ReadTheStandingRobotNearTheTruthAndRepeatAfterReset) {
  SimulatorOptions options;
  options.joint_sensor_seed = 11;
  Simulator sim(humanoid(), {}, options);
  for (int k = 0; k < 500; ++k) sim.step();
  const WalkingSensors s = sim.walkingSensors();
  const std::vector<double> truth = sim.robot().positions();
  ASSERT_EQ(s.q.size(), truth.size());
  const JointSensorOptions& o = options.joint_sensors;
  for (size_t j = 0; j < truth.size(); ++j)
    EXPECT_LE(std::abs(s.q[j] - truth[j]), (0.5 + 4 * o.encoder_noise) * kCount) << "joint " << j;
  for (int side = 0; side < 2; ++side) {
    EXPECT_GT(s.foot[side].force.z(), 10.0) << "the standing robot's weight on foot " << side;
    EXPECT_LE((s.foot[side].force - sim.footWrench(side).force).cwiseAbs().maxCoeff(), 4 * o.force_noise) << side;
  }
  sim.reset();
  for (int k = 0; k < 500; ++k) sim.step();
  const WalkingSensors again = sim.walkingSensors();
  EXPECT_EQ(again.q, s.q);
  EXPECT_EQ(again.foot[0].force, s.foot[0].force);
}

}  // namespace
}  // namespace ode_humanoid_sim
