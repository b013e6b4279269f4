// The attitude filter on synthetic IMU samples of known motions (the exact rates and specific
// forces of a rotation, with white noise and a gyroscope bias): roll and pitch against the
// truth, the bias learned, yaw drifting only by what is left of the bias.
#include "state_estimation/attitude_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

namespace state_estimation {
namespace {

constexpr double kG = 9.81, kDt = 0.005;  // 200 Hz
constexpr double kDeg = M_PI / 180;
const double kCalibration = AttitudeFilterOptions().standingTime();  // s: settling and calibration
const double kStart = kCalibration + 0.5;  // s: motions start after the filter's calibration

struct Motion {
  std::function<Eigen::Matrix3d(double)> orientation;   // body to world at t
  std::function<Eigen::Vector3d(double)> rate;          // body frame at t
  std::function<Eigen::Vector3d(double)> acceleration;  // world frame at t
};

// An IMU with `bias` (rad/s) and white noise of an ADIS16448 at 200 Hz (sigma per sample).
class Imu {
 public:
  Imu(const Eigen::Vector3d& bias, double gyro_sigma, double accel_sigma)
      : bias_(bias), gyro_sigma_(gyro_sigma), accel_sigma_(accel_sigma) {}
  void sample(const Motion& m, double t, Eigen::Vector3d* gyro, Eigen::Vector3d* accel) {
    const Eigen::Matrix3d r = m.orientation(t);
    *gyro = m.rate(t) + bias_ + noise(gyro_sigma_);
    *accel = r.transpose() * (m.acceleration(t) + Eigen::Vector3d(0, 0, kG)) + noise(accel_sigma_);
  }

 private:
  Eigen::Vector3d noise(double sigma) {
    return sigma * Eigen::Vector3d(normal_(rng_), normal_(rng_), normal_(rng_));
  }
  Eigen::Vector3d bias_;
  double gyro_sigma_, accel_sigma_;
  std::mt19937 rng_{7};
  std::normal_distribution<double> normal_;
};

// Runs the filter over `seconds` of `motion`, calling `check(t, filter)` after every sample.
void run(AttitudeFilter* filter, Imu* imu, const Motion& motion, double seconds,
         const std::function<void(double, const AttitudeFilter&)>& check) {
  for (int k = 1; k * kDt <= seconds + 1e-9; ++k) {
    const double t = k * kDt;
    Eigen::Vector3d gyro, accel;
    imu->sample(motion, t, &gyro, &accel);
    filter->update(gyro, accel, kDt);
    check(t, *filter);
  }
}

// Roll, pitch (the tilt of the body's z from the world's) and yaw of a body-to-world rotation.
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(-r(2, 0)), std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Matrix3d fromRollPitchYaw(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

const Eigen::Vector3d kBias(0.002, -0.001, 0.003);  // rad/s: twice an ADIS16448's turn-on spread

TEST(AttitudeFilter, StandingTiltedItFindsRollPitchAndTheBiasAndHoldsYaw) {
  const Eigen::Matrix3d tilt = fromRollPitchYaw(10 * kDeg, -5 * kDeg, 0);
  const Motion still{[&](double) { return tilt; }, [](double) { return Eigen::Vector3d::Zero(); },
                     [](double) { return Eigen::Vector3d::Zero(); }};
  AttitudeFilter filter;
  Imu imu(kBias, 2.356e-4 * std::sqrt(200.0), 2.256e-3 * std::sqrt(200.0));
  double start_yaw = NAN;
  run(&filter, &imu, still, 60.0, [&](double, const AttitudeFilter& f) {
    if (f.calibrated() && std::isnan(start_yaw)) start_yaw = rollPitchYaw(f.orientation().toRotationMatrix())[2];
  });
  ASSERT_TRUE(filter.calibrated());
  const Eigen::Vector3d rpy = rollPitchYaw(filter.orientation().toRotationMatrix());
  EXPECT_NEAR(rpy[0], 10 * kDeg, 0.2 * kDeg);
  EXPECT_NEAR(rpy[1], -5 * kDeg, 0.2 * kDeg);
  // Yaw is the filter's own from where it started (the tilt's smallest rotation differs from
  // roll-pitch-yaw angles by a little yaw). It drifts by what the calibration's white noise
  // leaves of the bias: sigma / sqrt(samples) rad/s, 5.6e-3 rad in the 53.5 s left after the
  // settling and 5 s of calibration (1 sigma); the bias not taken off would have turned it by
  // 0.16 rad.
  const double samples = 200.0 * AttitudeFilterOptions().calibration_time;
  const double left = 2.356e-4 * std::sqrt(200.0) / std::sqrt(samples) * (60.0 - kCalibration);
  EXPECT_LT(std::abs(rpy[2] - start_yaw), 3 * left);
  // Learned to about the calibration's noise (2.4e-4 rad/s per axis, 1 sigma) of a 3.7e-3 bias.
  EXPECT_NEAR((filter.gyroBias() - kBias).norm(), 0.0, 1e-3);
}

TEST(AttitudeFilter, TurningItIntegratesYawAndKeepsLevel) {
  // Standing kStart s (the calibration takes the first), then turning about the vertical at
  // 0.5 rad/s for 20 s.
  const auto yaw = [](double t) { return t < kStart ? 0.0 : 0.5 * (t - kStart); };
  const Motion turn{[&](double t) { return fromRollPitchYaw(0, 0, yaw(t)); },
                    [](double t) { return Eigen::Vector3d(0, 0, t < kStart ? 0.0 : 0.5); },
                    [](double) { return Eigen::Vector3d::Zero(); }};
  AttitudeFilter filter;
  Imu imu(kBias, 2.356e-4 * std::sqrt(200.0), 2.256e-3 * std::sqrt(200.0));
  double worst_tilt = 0, worst_yaw = 0;
  run(&filter, &imu, turn, kStart + 20.0, [&](double t, const AttitudeFilter& f) {
    if (!f.calibrated()) return;
    const Eigen::Matrix3d error = turn.orientation(t).transpose() * f.orientation().toRotationMatrix();
    const Eigen::Vector3d rpy = rollPitchYaw(error);
    worst_tilt = std::max(worst_tilt, std::hypot(rpy[0], rpy[1]));
    worst_yaw = std::max(worst_yaw, std::abs(rpy[2]));
  });
  EXPECT_LT(worst_tilt, 0.3 * kDeg);
  EXPECT_LT(worst_yaw, 0.5 * kDeg);  // 10 rad turned
}

TEST(AttitudeFilter, SwayingAndAcceleratingItStaysWithinADegree) {
  // A walk's torso: rolling +-5 degrees at 1 Hz (the steps), pitching +-3 at 2 Hz, and pushed
  // back and forth at +-1.5 m/s^2 along its heading, for 30 s from kStart.
  const double w1 = 2 * M_PI, w2 = 4 * M_PI;
  const auto roll = [&](double t) { return t < kStart ? 0.0 : 5 * kDeg * std::sin(w1 * (t - kStart)); };
  const auto pitch = [&](double t) { return t < kStart ? 0.0 : 3 * kDeg * std::sin(w2 * (t - kStart)); };
  const Motion sway{
      [&](double t) { return fromRollPitchYaw(roll(t), pitch(t), 0); },
      [&](double t) {
        if (t < kStart) return Eigen::Vector3d::Zero().eval();
        // Body rates of roll-pitch (yaw 0): w = R_x(roll)^T (0, pitch', 0) + (roll', 0, 0).
        const double droll = 5 * kDeg * w1 * std::cos(w1 * (t - kStart));
        const double dpitch = 3 * kDeg * w2 * std::cos(w2 * (t - kStart));
        return (Eigen::Vector3d(droll, 0, 0) +
                Eigen::AngleAxisd(roll(t), Eigen::Vector3d::UnitX()).toRotationMatrix().transpose() *
                    Eigen::Vector3d(0, dpitch, 0))
            .eval();
      },
      [&](double t) { return Eigen::Vector3d(t < kStart ? 0.0 : 1.5 * std::sin(w1 * (t - kStart)), 0, 0); }};
  AttitudeFilter filter;
  Imu imu(kBias, 2.356e-4 * std::sqrt(200.0), 2.256e-3 * std::sqrt(200.0));
  double worst = 0;
  run(&filter, &imu, sway, kStart + 30.0, [&](double t, const AttitudeFilter& f) {
    if (t < kStart) return;
    const Eigen::Matrix3d error = sway.orientation(t).transpose() * f.orientation().toRotationMatrix();
    const Eigen::Vector3d rpy = rollPitchYaw(error);
    worst = std::max(worst, std::hypot(rpy[0], rpy[1]));
  });
  EXPECT_LT(worst, 1.0 * kDeg);
}

// The robot stands up in its first second (the walking controller's start): a turn of 0.05 rad
// then, averaged into a 5 s calibration, would make a bias 1e-2 rad/s off; the calibration
// starts after settle_time and the bias is learnt as if it had stood still throughout.
TEST(AttitudeFilter, AMotionWhileSettlingDoesNotPassIntoTheBias) {
  const auto turning = [](double t) { return t < 1.0; };
  const Motion settle{[&](double t) { return fromRollPitchYaw(0, 0, 0.05 * std::min(t, 1.0)); },
                      [&](double t) { return Eigen::Vector3d(0, 0, turning(t) ? 0.05 : 0.0); },
                      [](double) { return Eigen::Vector3d::Zero(); }};
  AttitudeFilter filter;
  Imu imu(kBias, 2.356e-4 * std::sqrt(200.0), 2.256e-3 * std::sqrt(200.0));
  run(&filter, &imu, settle, kCalibration + 0.01, [](double, const AttitudeFilter&) {});
  ASSERT_TRUE(filter.calibrated());
  const double sigma = 2.356e-4 * std::sqrt(200.0) / std::sqrt(200.0 * AttitudeFilterOptions().calibration_time);
  EXPECT_NEAR(filter.gyroBias().z(), kBias.z(), 4 * sigma);
}

TEST(AttitudeFilter, BeforeCalibrationTheTiltComesFromTheAccelerometer) {
  AttitudeFilter filter;
  const Eigen::Matrix3d tilt = fromRollPitchYaw(0, 20 * kDeg, 0);
  filter.update(Eigen::Vector3d::Zero(), tilt.transpose() * Eigen::Vector3d(0, 0, kG), kDt);
  EXPECT_FALSE(filter.calibrated());
  EXPECT_NEAR(rollPitchYaw(filter.orientation().toRotationMatrix())[1], 20 * kDeg, 1e-9);
  filter.update(Eigen::Vector3d::Ones(), Eigen::Vector3d(0, 0, kG), 0.0);  // no time: ignored
  EXPECT_NEAR(rollPitchYaw(filter.orientation().toRotationMatrix())[1], 20 * kDeg, 1e-9);
}

// A heading measured otherwise (the legs', StateEstimator) pulls the integrated heading: a
// gyroscope whose yaw bias is 1e-3 rad/s more than the calibration measured, standing 2000 s
// with the reference at 0, ends within a degree (integrated alone: 2 rad; with the default
// gains the error b t exp(-t sqrt(ki)) is 0.6 degrees then) and has learnt that bias (but
// (1 + 5) exp(-5) = 4 % of it).
TEST(AttitudeFilter, AHeadingReferencePullsTheHeadingAndTeachesTheYawBias) {
  const Motion still{[](double) { return Eigen::Matrix3d::Identity().eval(); },
                     [](double) { return Eigen::Vector3d::Zero(); }, [](double) { return Eigen::Vector3d::Zero(); }};
  const Eigen::Vector3d extra(0, 0, 1e-3);
  AttitudeFilter filter;
  Imu imu(kBias, 2.356e-4 * std::sqrt(200.0), 2.256e-3 * std::sqrt(200.0));
  run(&filter, &imu, still, kCalibration + 0.01, [](double, const AttitudeFilter&) {});
  ASSERT_TRUE(filter.calibrated());
  Imu drifted(kBias + extra, 2.356e-4 * std::sqrt(200.0), 2.256e-3 * std::sqrt(200.0));
  filter.setHeadingReference(0.0);
  run(&filter, &drifted, still, 2000.0, [](double, const AttitudeFilter&) {});
  EXPECT_LT(std::abs(rollPitchYaw(filter.orientation().toRotationMatrix())[2]), 1 * kDeg);
  EXPECT_NEAR(filter.gyroBias().z(), kBias.z() + extra.z(), 0.2 * extra.z());
}

// Set to an orientation off the gravity's tilt (another sensor's), the filter goes on from it
// and the accelerometer pulls the tilt back at kp: after 1/kp s a third of the offset is left.
TEST(AttitudeFilter, SetToAnotherOrientationItGoesOnFromThere) {
  const Motion still{[](double) { return Eigen::Matrix3d::Identity().eval(); },
                     [](double) { return Eigen::Vector3d::Zero(); }, [](double) { return Eigen::Vector3d::Zero(); }};
  AttitudeFilter filter;
  Imu imu(Eigen::Vector3d::Zero(), 0.0, 0.0);
  run(&filter, &imu, still, kCalibration + 0.01, [](double, const AttitudeFilter&) {});
  filter.setOrientation(Eigen::Quaterniond(fromRollPitchYaw(0.02, 0, 1.0)));
  EXPECT_NEAR(rollPitchYaw(filter.orientation().toRotationMatrix())[0], 0.02, 1e-9);
  run(&filter, &imu, still, 1 / AttitudeFilterOptions().kp, [](double, const AttitudeFilter&) {});
  const Eigen::Vector3d rpy = rollPitchYaw(filter.orientation().toRotationMatrix());
  EXPECT_NEAR(rpy[0], 0.02 * std::exp(-1.0), 0.002);
  EXPECT_NEAR(rpy[2], 1.0, 1e-3);  // the heading is kept
}

TEST(AttitudeFilter, RefusesOptionsOutOfRange) {
  AttitudeFilterOptions o;
  o.accept = 1.5;
  EXPECT_THROW(AttitudeFilter{o}, std::invalid_argument);
  o = AttitudeFilterOptions();
  o.gravity = 0;
  EXPECT_THROW(AttitudeFilter{o}, std::invalid_argument);
  o = AttitudeFilterOptions();
  o.kp = -1;
  EXPECT_THROW(AttitudeFilter{o}, std::invalid_argument);
  o = AttitudeFilterOptions();
  o.heading_ki = -1;
  EXPECT_THROW(AttitudeFilter{o}, std::invalid_argument);
}

}  // namespace
}  // namespace state_estimation
