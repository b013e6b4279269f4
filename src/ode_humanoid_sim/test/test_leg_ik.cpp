// Analytic leg IK against the URDF's forward kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ode_humanoid_sim/leg_ik.h"
#include "test_util.h"

namespace ode_humanoid_sim {
namespace {

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(LegIk, ReadsTheLegGeometryFromTheUrdf) {
  const LegKinematics left(humanoid(), 0), right(humanoid(), 1);
  EXPECT_NEAR(left.hip().y(), 0.05, 1e-12);
  EXPECT_NEAR(right.hip().y(), -0.05, 1e-12);
  EXPECT_NEAR(left.thigh(), 0.100, 1e-12);
  EXPECT_NEAR(left.shin(), 0.103, 1e-12);
  EXPECT_NEAR(left.ankleToSole(), 0.046, 1e-12);
  EXPECT_EQ(humanoid().joints()[right.jointIndices()[3]].name, "r_knee");
}

TEST(LegIk, AgreesWithTheModelsForwardKinematics) {
  const RobotModel& m = humanoid();
  std::mt19937 rng(5);
  for (int side = 0; side < 2; ++side) {
    const LegKinematics leg(m, side);
    for (int n = 0; n < 50; ++n) {
      std::vector<double> q(m.joints().size(), 0.0);
      LegAngles a;
      for (int i = 0; i < 6; ++i)
        a[i] = q[leg.jointIndices()[i]] =
            std::uniform_real_distribution<double>(leg.lower(i), leg.upper(i))(rng);
      const auto fk = m.forwardKinematics(q);
      const Eigen::Isometry3d sole = fk[m.root()].inverse() * fk[m.linkIndex(side ? "r_sole" : "l_sole")];
      EXPECT_TRUE(leg.soleInBase(a).isApprox(sole, 1e-12));
    }
  }
}

// Random sole poses the leg can reach: from random joint angles away from the knee's
// singularity, so that the solution is unique; the base itself anywhere.
TEST(LegIk, RoundTripsRandomReachablePoses) {
  const RobotModel& m = humanoid();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int solved = 0;
  for (int side = 0; side < 2; ++side) {
    const LegKinematics leg(m, side);
    for (int n = 0; n < 2000; ++n) {
      LegAngles a;
      for (int i = 0; i < 6; ++i) {
        const double lo = i == 3 ? 0.05 : leg.lower(i), hi = leg.upper(i);
        a[i] = lo + (hi - lo) * unit(rng);
      }
      // The hip-roll/pitch pair is singular at roll = +-pi/2 only, far outside the limits;
      // the ankle roll/pitch and hip yaw/roll likewise.
      Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
      base.translation() = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 4 - Eigen::Vector3d(2, 2, 0);
      base.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
      const Eigen::Isometry3d sole = base * leg.soleInBase(a);
      const LegIkResult r = leg.solve(base, sole);
      ASSERT_EQ(r.status, IkStatus::kExact) << "side " << side << " sample " << n;
      const Eigen::Isometry3d back = base * leg.soleInBase(r.q);
      EXPECT_LT((back.translation() - sole.translation()).norm(), 1e-9);
      EXPECT_LT(angleBetween(back.linear(), sole.linear()), 1e-9);
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.q[i], a[i], 1e-7) << "joint " << i;
      ++solved;
    }
  }
  EXPECT_EQ(solved, 4000);
}

TEST(LegIk, StandingPoseIsTheZeroPosture) {
  const LegKinematics leg(humanoid(), 0);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = 0.249;
  Eigen::Isometry3d sole = Eigen::Isometry3d::Identity();
  sole.translation().y() = 0.05;
  const LegIkResult r = leg.solve(base, sole);
  EXPECT_EQ(r.status, IkStatus::kExact);
  for (double v : r.q) EXPECT_NEAR(v, 0.0, 1e-6);
}

TEST(LegIk, ReportsUnreachablePoses) {
  const LegKinematics leg(humanoid(), 1);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = 0.30;  // the sole 5 cm below what the stretched leg reaches
  Eigen::Isometry3d sole = Eigen::Isometry3d::Identity();
  sole.translation() = Eigen::Vector3d(0.02, -0.05, 0.0);
  LegIkResult r = leg.solve(base, sole);
  EXPECT_EQ(r.status, IkStatus::kOutOfReach);
  EXPECT_STREQ(toString(r.status), "out of reach");
  // The nearest pose: the leg stretched towards the target.
  EXPECT_NEAR(r.q[3], 0.0, 1e-12);
  const Eigen::Vector3d reached = (base * leg.soleInBase(r.q)).translation();
  const Eigen::Vector3d dir = (sole.translation() + Eigen::Vector3d(0, 0, 0.046) - base * leg.hip()).normalized();
  EXPECT_LT(((reached + Eigen::Vector3d(0, 0, 0.046) - base * leg.hip()).normalized() - dir).norm(), 1e-9);

  // Within reach, but the foot turned inwards beyond the hip yaw limit (0.75 rad).
  base.translation().z() = 0.23;
  sole.linear() = Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r = leg.solve(base, sole);
  EXPECT_EQ(r.status, IkStatus::kJointLimits);
  EXPECT_EQ(r.limit_joint, 0);
  EXPECT_NEAR(r.limit_excess, 1.2 - 0.75, 1e-9);
  // The angles are the unclamped exact solution.
  const Eigen::Isometry3d back = base * leg.soleInBase(r.q);
  EXPECT_LT((back.translation() - sole.translation()).norm(), 1e-9);
}

}  // namespace
}  // namespace ode_humanoid_sim
