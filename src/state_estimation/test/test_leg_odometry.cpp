// LegOdometry on synthetic walks whose truth is known: the soles set down on the ground and
// the base moving (and tilting) between them, the soles seen from the base as forward
// kinematics would give them, the forces as the support phases load the feet.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "state_estimation/leg_odometry.h"
#include "synthetic_walk.h"

namespace state_estimation {
namespace {

TEST(LegOdometry, StartsOnTheGroundUnderTheBaseHeadingAlongIt) {
  LegOdometry odom;
  const Eigen::Isometry3d base = pose(3, -2, 0.22, 1.0, 0.02, -0.03);
  const Eigen::Isometry3d sole[2] = {pose(3, -1.95, 0, 1.0), pose(3, -2.05, 0, 1.0)};
  const Eigen::Isometry3d in_base[2] = {base.inverse() * sole[0], base.inverse() * sole[1]};
  const double force[2] = {100, 100};
  odom.update(in_base, force, attitudeOf(base));
  const Eigen::Isometry3d& b = odom.baseInOdom();
  EXPECT_NEAR(b.translation().x(), 0, 1e-12);
  EXPECT_NEAR(b.translation().y(), 0, 1e-12);
  EXPECT_NEAR(b.translation().z(), 0.22, 1e-9);
  EXPECT_NEAR(headingOf(b.linear()), 0, 1e-9);
  // The tilt is the base's: its up axis as the world sees it.
  EXPECT_NEAR((b.linear().row(2) - base.linear().row(2)).norm(), 0, 1e-9);
  EXPECT_EQ(odom.stanceSide(), 0);
}

TEST(LegOdometry, FollowsAStraightWalkExactlyWithoutSlip) {
  Walk walk;
  walk.tilt = 0.05;
  LegOdometry odom;
  const auto [pos, rot] = walk.error(20, &odom);
  EXPECT_LT(pos, 1e-9);
  EXPECT_LT(rot, 1e-9);
  EXPECT_EQ(odom.stanceChanges(), 19);  // at each lift after the first (the left stood): not in double support
}

TEST(LegOdometry, FollowsATurningWalkWithTheTiltFromTheImu) {
  Walk walk;
  walk.turn = 0.2;
  walk.tilt = 0.08;
  LegOdometry odom;
  const auto [pos, rot] = walk.error(40, &odom);  // eight turns through pi
  EXPECT_LT(pos, 1e-9);
  EXPECT_LT(rot, 1e-9);
}

TEST(LegOdometry, WithoutAnImuASoleOnItsEdgeTiltsTheEstimate) {
  // Flat soles give the tilt without an IMU; a stance sole rolled on its edge (as foot damping
  // rolls it) would be read as the base's roll.
  Walk walk;
  walk.with_imu = false;
  LegOdometry odom;
  EXPECT_LT(walk.error(10, &odom).second, 1e-9);
  LegOdometry with, without;
  const Eigen::Isometry3d base = pose(0, 0, 0.22, 0);
  const Eigen::Isometry3d edge = pose(0, 0.05, 0, 0, 0.05);  // rolled 0.05 rad
  const Eigen::Isometry3d in_base[2] = {base.inverse() * edge, base.inverse() * pose(0, -0.05, 0, 0)};
  const double force[2] = {150, 0};
  with.update(in_base, force, attitudeOf(base));
  without.update(in_base, force);
  EXPECT_LT(Eigen::AngleAxisd(with.baseInOdom().linear()).angle(), 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(without.baseInOdom().linear()).angle(), 0.05, 1e-9);
}

TEST(LegOdometry, KeepsTheStanceUntilItLiftsAndTheOtherCarries) {
  LegOdometry odom;
  const Eigen::Isometry3d in_base[2] = {pose(0, 0.05, -0.22, 0), pose(0, -0.05, -0.22, 0)};
  const double both[2] = {100, 100}, right[2] = {2, 198}, none[2] = {0, 0};
  odom.update(in_base, both);
  odom.update(in_base, both);
  EXPECT_EQ(odom.stanceSide(), 0);
  odom.update(in_base, none);  // in the air (a fall, a bounce): nothing carries, nothing changes
  EXPECT_EQ(odom.stanceSide(), 0);
  odom.update(in_base, right);
  EXPECT_EQ(odom.stanceSide(), 1);
  EXPECT_EQ(odom.stanceChanges(), 1);
}

// Each leg's forward kinematics 3 mrad off in heading, at random, at every sample. Were the
// landing sole put where the legs say at the instant of the switch, each switch would add both
// legs' noise to the heading, sqrt(2) x 3 mrad, a random walk of 0.042 rad over 100 switches;
// the mean over the double support's 19 samples takes sqrt(19) of that: 0.0097 rad. Over ten
// seeds the final heading's RMS error stays within twice that.
TEST(LegOdometry, TheLandingSoleStandsWhereTheLegsPutItOverTheDoubleSupport) {
  double sum_sq = 0;
  const int seeds = 10;
  for (int seed = 1; seed <= seeds; ++seed) {
    Walk walk;
    walk.fk_heading_noise = 0.003;
    walk.fk_position_noise = 0.001;
    walk.seed = seed;
    LegOdometry odom;
    double heading_error = 0;
    walk.error(101, &odom, &heading_error);
    EXPECT_EQ(odom.stanceChanges(), 100);
    sum_sq += heading_error * heading_error;
  }
  EXPECT_LT(std::sqrt(sum_sq / seeds), 2 * std::sqrt(2.0) * 0.003 * std::sqrt(100.0 / 19));
}

TEST(LegOdometry, RefusesANegativeContactForce) {
  LegOdometryOptions o;
  o.contact_force = -1;
  try {
    LegOdometry odom(o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact_force"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace state_estimation
