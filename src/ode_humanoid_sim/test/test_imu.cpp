// The IMU: its noise against the model's figures (white noise per sample, the bias's random
// walk, the turn-on bias), and on the simulated robot standing still: gravity, no rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "ode_humanoid_sim/imu.h"
#include "ode_humanoid_sim/simulator.h"
#include "test_util.h"

namespace ode_humanoid_sim {
namespace {

ImuOptions noiseless() {
  ImuOptions o;
  o.gyro_noise_density = o.gyro_bias_random_walk = o.gyro_turn_on_bias = 0;
  o.accel_noise_density = o.accel_bias_random_walk = o.accel_turn_on_bias = 0;
  return o;
}

double stddev(const std::vector<double>& v) {
  double mean = 0, sq = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  for (double x : v) sq += (x - mean) * (x - mean);
  return std::sqrt(sq / (v.size() - 1));
}

TEST(ImuModel, WhiteNoiseIsTheDensityOverTheSamplePeriodsRoot) {
  ImuOptions o = noiseless();
  o.rate = 400;
  o.gyro_noise_density = 2e-4;
  o.accel_noise_density = 2e-3;
  ImuModel imu(o, 5);
  std::vector<double> gyro[3], accel[3];
  const Eigen::Vector3d omega(0.1, -0.2, 0.3), force(0, 0, 9.81);
  for (int k = 0; k < 20000; ++k) {
    const ImuReading r = imu.measure(omega, force);
    for (int i = 0; i < 3; ++i) {
      gyro[i].push_back(r.angular_velocity[i] - omega[i]);
      accel[i].push_back(r.linear_acceleration[i] - force[i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(stddev(gyro[i]) / (2e-4 * std::sqrt(400.0)), 1.0, 0.05) << i;  // 0.5 % expected
    EXPECT_NEAR(stddev(accel[i]) / (2e-3 * std::sqrt(400.0)), 1.0, 0.05) << i;
  }
  EXPECT_DOUBLE_EQ(imu.gyroSampleSigma(), 2e-4 * 20);
  EXPECT_DOUBLE_EQ(imu.accelSampleSigma(), 2e-3 * 20);
}

TEST(ImuModel, BiasWandersAsARandomWalkOfTheGivenDensity) {
  ImuOptions o = noiseless();
  o.rate = 200;
  o.gyro_bias_random_walk = 2e-5;
  o.accel_bias_random_walk = 3e-3;
  std::vector<double> gyro, accel;
  for (unsigned seed = 1; seed <= 400; ++seed) {
    ImuModel imu(o, seed);
    ImuReading r;
    for (int k = 0; k < 400; ++k) r = imu.measure(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());  // 2 s
    for (int i = 0; i < 3; ++i) {
      gyro.push_back(r.angular_velocity[i]);  // no white noise: the bias itself
      accel.push_back(r.linear_acceleration[i]);
    }
  }
  // After T = 2 s the bias's standard deviation is sigma_b sqrt(T); 1200 draws: about 2 %.
  EXPECT_NEAR(stddev(gyro) / (2e-5 * std::sqrt(2.0)), 1.0, 0.1);
  EXPECT_NEAR(stddev(accel) / (3e-3 * std::sqrt(2.0)), 1.0, 0.1);
}

TEST(ImuModel, TurnOnBiasComesFromTheSeed) {
  ImuOptions o = noiseless();
  o.gyro_turn_on_bias = 1e-3;
  o.accel_turn_on_bias = 2e-2;
  EXPECT_EQ(ImuModel(o, 3).gyroBias(), ImuModel(o, 3).gyroBias());
  EXPECT_NE(ImuModel(o, 3).gyroBias(), ImuModel(o, 4).gyroBias());
  std::vector<double> gyro, accel;
  for (unsigned seed = 1; seed <= 400; ++seed) {
    const ImuModel imu(o, seed);
    for (int i = 0; i < 3; ++i) {
      gyro.push_back(imu.gyroBias()[i]);
      accel.push_back(imu.accelBias()[i]);
    }
  }
  EXPECT_NEAR(stddev(gyro) / 1e-3, 1.0, 0.1);
  EXPECT_NEAR(stddev(accel) / 2e-2, 1.0, 0.1);
}

TEST(ImuModel, RefusesFiguresOutOfRange) {
  ImuOptions o;
  o.rate = 0;
  EXPECT_THROW(ImuModel{o}, std::invalid_argument);
  o = ImuOptions();
  o.accel_noise_density = -1e-3;
  try {
    ImuModel imu(o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("accel_noise_density"), std::string::npos) << e.what();
  }
}

// Standing still, the torso's IMU feels gravity upwards (the specific force) and no rotation:
// the link's frame and gravity's sign, at the rate asked.
TEST(SimulatedImu, StandingStillItReadsGravityUpAndNoRotation) {
  for (const double yaw : {0.0, 2.0}) {
    SimulatorOptions options;
    options.imu = noiseless();
    options.start_yaw = yaw;
    Simulator sim(humanoid(), {}, options);
    ASSERT_TRUE(sim.hasImu());
    uint64_t seen = 0;
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
    int averaged = 0;
    for (int i = 0; i < 1000; ++i) {  // 1 s at 1 kHz
      sim.step();
      if (sim.imuSamples() == seen) continue;
      seen = sim.imuSamples();
      EXPECT_EQ(sim.imuStampNs(), sim.timeNs());
      EXPECT_EQ(sim.imuStampNs() % 5000000, 0);  // 200 Hz
      if (sim.timeNs() < 300000000) continue;   // the robot settles on its feet first
      force += sim.imuReading().linear_acceleration;
      omega += sim.imuReading().angular_velocity;
      ++averaged;
    }
    EXPECT_EQ(seen, 200u);
    force /= averaged;
    omega /= averaged;
    EXPECT_NEAR(force.z(), 9.81, 0.05) << yaw;
    EXPECT_NEAR(force.head<2>().norm(), 0.0, 0.2) << yaw;  // the torso stands within about 1 degree
    EXPECT_NEAR(omega.norm(), 0.0, 0.01) << yaw;
  }
}

// (One simulator steps at a time: ODE's solver has one random generator for the process.)
TEST(SimulatedImu, NoiseAndResetAreRepeatable) {
  SimulatorOptions options;
  options.imu_seed = 9;
  const auto run = [](Simulator& sim) {
    for (int i = 0; i < 100; ++i) sim.step();
    return sim.imuReading();
  };
  Simulator a(humanoid(), {}, options);
  const ImuReading first = run(a);
  a.reset();
  const ImuReading again = run(a);
  EXPECT_EQ(again.angular_velocity, first.angular_velocity);
  EXPECT_EQ(again.linear_acceleration, first.linear_acceleration);
  Simulator b(humanoid(), {}, options);
  EXPECT_EQ(run(b).linear_acceleration, first.linear_acceleration);
  options.imu_seed = 10;
  Simulator c(humanoid(), {}, options);
  EXPECT_NE(run(c).linear_acceleration, first.linear_acceleration);
  SimulatorOptions none;
  none.imu_link = "";
  EXPECT_FALSE(Simulator(humanoid(), {}, none).hasImu());
  none.imu_link = "no_such_link";
  EXPECT_ANY_THROW(Simulator(humanoid(), {}, none));
}

}  // namespace
}  // namespace ode_humanoid_sim
