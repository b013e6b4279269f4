// The StateEstimator on synthetic walks (synthetic_walk.h) with an IMU on the base whose
// readings follow from the walk's truth: the rate of the turn between samples, the specific
// force from the positions' second differences, plus a gyroscope bias that changes after the
// calibration (as a bias wanders over minutes) or noise on the legs' forward kinematics.
#include "state_estimation/state_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "synthetic_walk.h"

namespace state_estimation {
namespace {

constexpr double kDt = 0.0125;  // s per sample: a step (41 samples) in half a second
constexpr double kDeg = M_PI / 180;

struct ImuWalk {
  Eigen::Vector3d bias_after_calibration = Eigen::Vector3d::Zero();  // rad/s, added to the gyroscope
  double fk_heading_noise = 0.0;  // rad, 1 sigma per sample and leg
  unsigned seed = 1;
  // Worst and final heading error (rad), worst position error (m) against the truth.
  double worst_heading = 0, final_heading = 0, worst_position = 0;

  // Stands for the calibration, then walks `walk`, feeding `estimator` every sample.
  void go(const Walk& walk, int steps, StateEstimator* estimator) {
    std::vector<Walk::Sample> samples = walk.samples(steps);
    const double calibration = AttitudeFilterOptions().standingTime();
    samples.insert(samples.begin(), static_cast<size_t>(calibration / kDt) + 2, samples.front());
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::Isometry3d odom_from_world = Eigen::Isometry3d::Identity();
    for (size_t n = 0; n < samples.size(); ++n) {
      const Walk::Sample& s = samples[n];
      if (n > 0) estimator->addImu(gyro(samples, n), accel(samples, n), kDt);
      Eigen::Isometry3d in_base[2] = {s.base.inverse() * s.sole[0], s.base.inverse() * s.sole[1]};
      for (Eigen::Isometry3d& leg : in_base) leg = pose(0, 0, 0, fk_heading_noise * normal(rng)) * leg;
      estimator->addLegs(in_base, s.force, Eigen::Isometry3d::Identity());  // the IMU at the base
      if (n == 0) odom_from_world = estimator->baseInOdom() * s.base.inverse();
      if (!estimator->ready()) continue;
      const Eigen::Isometry3d truth = odom_from_world * s.base, estimate = estimator->baseInOdom();
      final_heading = wrapAngle(headingOf(estimate.linear()) - headingOf(truth.linear()));
      worst_heading = std::max(worst_heading, std::abs(final_heading));
      worst_position = std::max(worst_position, (estimate.translation() - truth.translation()).norm());
    }
  }

  Eigen::Vector3d gyro(const std::vector<Walk::Sample>& s, size_t n) const {
    const Eigen::AngleAxisd turn(s[n - 1].base.linear().transpose() * s[n].base.linear());
    const bool calibrated = n * kDt > AttitudeFilterOptions().standingTime() + kDt;
    return turn.axis() * (turn.angle() / kDt) + (calibrated ? bias_after_calibration : Eigen::Vector3d::Zero());
  }
  static Eigen::Vector3d accel(const std::vector<Walk::Sample>& s, size_t n) {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    if (n + 1 < s.size())
      a = (s[n + 1].base.translation() - 2 * s[n].base.translation() + s[n - 1].base.translation()) / (kDt * kDt);
    return s[n].base.linear().transpose() * (a + Eigen::Vector3d(0, 0, 9.81));
  }
};

TEST(StateEstimator, IsTheLegsOdometryUntilCalibratedThenReady) {
  StateEstimator estimator;
  const Eigen::Isometry3d in_base[2] = {pose(0, 0.05, -0.22, 0), pose(0, -0.05, -0.22, 0)};
  const double force[2] = {100, 100};
  const double calibration = AttitudeFilterOptions().standingTime();
  for (int n = 0; n * kDt < calibration - kDt; ++n) {
    estimator.addImu(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), kDt);
    estimator.addLegs(in_base, force, Eigen::Isometry3d::Identity());
    ASSERT_FALSE(estimator.ready()) << "at " << n * kDt << " s";
    EXPECT_NEAR((estimator.baseInOdom().translation() - estimator.legs().baseInOdom().translation()).norm(), 0, 1e-12);
  }
  for (int n = 0; n < 3; ++n) {
    estimator.addImu(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), kDt);
    estimator.addLegs(in_base, force, Eigen::Isometry3d::Identity());
  }
  EXPECT_TRUE(estimator.ready());
  EXPECT_NEAR((estimator.baseInOdom().translation() - Eigen::Vector3d(0, 0, 0.22)).norm(), 0, 1e-9);
  // Without an IMU there is nothing to calibrate: the legs' odometry is ready at once.
  StateEstimator legs_only;
  legs_only.addLegs(in_base, force, std::nullopt);
  EXPECT_TRUE(legs_only.ready());
}

TEST(StateEstimator, FollowsATurningTiltingWalkFromExactSensors) {
  Walk walk;
  walk.turn = 0.2;
  walk.tilt = 0.05;
  StateEstimator estimator;
  ImuWalk run;
  run.go(walk, 40, &estimator);  // eight turns through pi
  EXPECT_LT(run.worst_heading, 0.1 * kDeg);
  EXPECT_LT(run.worst_position, 0.002);
}

// The gyroscope's bias 5e-4 rad/s (about ten minutes of an ADIS16448's bias random walk) off
// what the calibration measured, for a 1200 s walk turning 0.05 rad a step: integrated alone
// it would turn the heading by 0.6 rad (34 degrees). The legs' heading pulls it back and
// learns the bias: with the default gains (the error's natural frequency w = sqrt(heading_ki)
// = 0.0025 rad/s, damping 1) the error b t exp(-w t) peaks at b / (e w) = 4.2 degrees at 400 s
// and has decayed to 1.7 degrees at 1200 s, the bias learnt but (1 + 3) exp(-3) = 20 % of it.
TEST(StateEstimator, TheLegsTeachTheGyroscopeABiasThatWanderedAfterCalibration) {
  Walk walk;
  walk.turn = 0.05;
  StateEstimator estimator;
  ImuWalk run;
  run.bias_after_calibration = Eigen::Vector3d(0, 0, 5e-4);
  const double calibrated_bias = 0;  // the gyroscope read no bias while standing
  run.go(walk, 2400, &estimator);
  std::printf("[ figures  ] heading error worst %.2f deg, final %.2f deg; yaw bias learnt %.2e rad/s of 5e-4\n",
              run.worst_heading / kDeg, run.final_heading / kDeg, estimator.attitude().gyroBias().z());
  EXPECT_LT(run.worst_heading, 5.5 * kDeg);
  EXPECT_LT(std::abs(run.final_heading), 2.5 * kDeg);
  EXPECT_NEAR(estimator.attitude().gyroBias().z(), calibrated_bias + 5e-4, 0.35 * 5e-4);
}

// Each leg's forward kinematics 3 mrad off in heading at random at every sample (as the
// encoders' counts and noise put them): the legs' odometry alone random-walks with every
// landing; the fused heading follows the exact gyroscope and only slowly the legs. Over ten
// seeds of 101 steps (50 s) its final error's RMS stays under half the legs'.
TEST(StateEstimator, WithNoisyLegsTheHeadingIsTheGyroscopesSmoothOne) {
  double fused_sq = 0, legs_sq = 0;
  const int seeds = 10;
  for (int seed = 1; seed <= seeds; ++seed) {
    Walk walk;
    walk.turn = 0.05;
    StateEstimator estimator;
    ImuWalk run;
    run.fk_heading_noise = 0.003;
    run.seed = seed;
    run.go(walk, 101, &estimator);
    fused_sq += run.final_heading * run.final_heading;
    // The legs' own heading against the truth: the fused one's error less what the two differ.
    const double legs_error = run.final_heading - wrapAngle(headingOf(estimator.baseInOdom().linear()) -
                                                            headingOf(estimator.legs().baseInOdom().linear()));
    legs_sq += legs_error * legs_error;
  }
  std::printf("[ figures  ] final heading error RMS: fused %.4f rad, legs alone %.4f rad\n", std::sqrt(fused_sq / seeds),
              std::sqrt(legs_sq / seeds));
  EXPECT_GT(std::sqrt(legs_sq / seeds), 0.005);  // the legs did drift
  EXPECT_LT(std::sqrt(fused_sq / seeds), 0.5 * std::sqrt(legs_sq / seeds));
}

TEST(StateEstimator, RefusesBadOptionsNamingThem) {
  StateEstimatorOptions o;
  o.attitude.heading_kp = -1;
  try {
    checkOptions(o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("heading_kp"), std::string::npos) << e.what();
  }
  o = StateEstimatorOptions();
  o.legs.contact_force = -1;
  EXPECT_THROW(StateEstimator{o}, std::invalid_argument);
}

}  // namespace
}  // namespace state_estimation
