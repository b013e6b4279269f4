// RobotModel -> ODE: bodies, joints, servos and the humanoid standing on its own.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ode_humanoid_sim/physics.h"
#include "test_util.h"

namespace ode_humanoid_sim {
namespace {

// The root pose that puts both soles on the ground in posture q.
Eigen::Isometry3d standingPose(const RobotModel& m, const std::vector<double>& q) {
  const auto poses = m.forwardKinematics(q);
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  root.translation().z() = -poses[m.linkIndex("l_sole")].translation().z();
  return root;
}

double tiltOf(const Eigen::Isometry3d& pose) {
  return std::acos(std::clamp((pose.linear() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
}

TEST(OdeRobot, HumanoidBecomesOneBodyPerMovingPart) {
  PhysicsWorld world;
  OdeRobot robot(world, humanoid(), standingPose(humanoid(), {}));
  EXPECT_EQ(robot.bodyCount(), 21u);  // base_link + one per actuated joint
  EXPECT_EQ(robot.odeJointCount(), 20u);
  EXPECT_NEAR(robot.mass(), humanoid().totalMass(), 1e-9);
}

TEST(OdeRobot, CraneLumpsItsFixedHookAndKeepsTheRotatedInertia) {
  PhysicsWorld world;
  const RobotModel crane = RobotModel::fromUrdfFile(kData + "/crane.urdf");
  OdeRobot robot(world, crane, Eigen::Isometry3d::Identity());
  EXPECT_EQ(robot.bodyCount(), 3u);
  EXPECT_EQ(robot.odeJointCount(), 2u);
  EXPECT_NEAR(robot.mass(), 25.5, 1e-9);
  // Trolley 1 kg at its origin, hook 0.5 kg 0.2 m below: COM 1/15 m below the trolley.
  const int trolley = crane.linkIndex("trolley");
  const Eigen::Vector3d com = robot.bodyCom(trolley) - robot.linkPose(trolley).translation();
  EXPECT_NEAR(com.z(), -0.2 / 3, 1e-9);
  EXPECT_TRUE(robot.bodyOf(crane.linkIndex("hook")) == robot.bodyOf(trolley));
  const Eigen::Matrix3d i = robot.bodyInertiaWorld(crane.linkIndex("jib"));
  EXPECT_NEAR(i(0, 0), 0.1, 1e-9);
  EXPECT_NEAR(i(1, 1), 1.0, 1e-9);
  EXPECT_NEAR(i(2, 2), 1.05, 1e-9);
}

TEST(OdeRobot, ServosReachTargetsAndOdeAgreesWithForwardKinematics) {
  PhysicsOptions options;
  options.gravity = Eigen::Vector3d::Zero();
  PhysicsWorld world(options);
  const RobotModel& m = humanoid();
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation().z() = 3.0;  // far from the ground
  OdeRobot robot(world, m, up);
  std::mt19937 rng(42);
  std::vector<double> target(m.joints().size(), 0.0);
  for (size_t j = 0; j < target.size(); ++j) {
    const JointModel& joint = m.joints()[j];
    if (!joint.actuated()) continue;
    // A random posture, kept clear of the limits and of self-contact.
    const double mid = 0.5 * (joint.lower + joint.upper);
    target[j] = mid + std::uniform_real_distribution<double>(-0.2, 0.2)(rng) * (joint.upper - joint.lower) * 0.5;
  }
  robot.setTargets(target);
  for (int i = 0; i < 3000; ++i) {
    robot.driveServos();
    world.step();
  }
  const std::vector<double> q = robot.positions();
  for (size_t j = 0; j < q.size(); ++j)
    if (m.joints()[j].actuated()) {
      EXPECT_NEAR(q[j], target[j], 0.01) << m.joints()[j].name;
    }
  // Every link where forward kinematics of the measured angles puts it, seen from the root.
  const auto fk = m.forwardKinematics(q);
  const Eigen::Isometry3d root = robot.linkPose(m.root());
  for (size_t l = 0; l < fk.size(); ++l) {
    const Eigen::Isometry3d ode = root.inverse() * robot.linkPose(static_cast<int>(l));
    EXPECT_LT((ode.translation() - fk[l].translation()).norm(), 1e-3) << m.links()[l].name;
    EXPECT_LT(Eigen::AngleAxisd(ode.linear().transpose() * fk[l].linear()).angle(), 1e-2)
        << m.links()[l].name;
  }
}

TEST(OdeRobot, CraneSliderAndContinuousJointMoveAsTheModelSays) {
  PhysicsOptions options;
  options.gravity = Eigen::Vector3d::Zero();
  PhysicsWorld world(options);
  const RobotModel crane = RobotModel::fromUrdfFile(kData + "/crane.urdf");
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation().z() = 2.0;
  OdeRobot robot(world, crane, up);
  std::vector<double> target(crane.joints().size(), 0.0);
  target[crane.jointIndex("slew")] = 4.0;            // beyond pi: continuous
  target[crane.jointIndex("trolley_travel")] = 0.9;  // beyond the 0.5 m limit: clamped
  robot.setTargets(target);
  for (int i = 0; i < 8000; ++i) {
    robot.driveServos();
    world.step();
  }
  const std::vector<double> q = robot.positions();
  EXPECT_NEAR(q[crane.jointIndex("trolley_travel")], 0.5, 0.01);
  const auto fk = crane.forwardKinematics(q);
  const Eigen::Isometry3d hook =
      robot.linkPose(crane.root()).inverse() * robot.linkPose(crane.linkIndex("hook"));
  EXPECT_LT((hook.translation() - fk[crane.linkIndex("hook")].translation()).norm(), 1e-3);
  // The jib turned 4 rad against the (free-floating, counter-turning) tower.
  EXPECT_NEAR(q[crane.jointIndex("slew")], 4.0, 0.01);
  const Eigen::Vector3d jib_x = (robot.linkPose(crane.root()).inverse() *
                                 robot.linkPose(crane.linkIndex("jib"))).linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(jib_x.y(), jib_x.x()), std::remainder(4.0, 2 * M_PI), 0.02);
}

TEST(OdeRobot, HumanoidHoldsItsStandingPostureForTenSeconds) {
  PhysicsWorld world;
  const RobotModel& m = humanoid();
  const std::vector<double> q0(m.joints().size(), 0.0);
  OdeRobot robot(world, m, standingPose(m, q0), q0);
  const int base = m.linkIndex("base_link"), torso = m.linkIndex("torso");
  const double height0 = robot.linkPose(base).translation().z();
  for (int i = 0; i < 10000; ++i) {
    robot.driveServos();
    world.step();
  }
  EXPECT_NEAR(world.time(), 10.0, 1e-6);
  EXPECT_LT(tiltOf(robot.linkPose(torso)), 2.0 * M_PI / 180.0);
  EXPECT_NEAR(robot.linkPose(base).translation().z(), height0, 0.01);
  // Standing still: the ground carries the robot's weight through the two feet.
  const double support = world.contactForce(robot.bodyOf(m.linkIndex("l_foot"))).z() +
                         world.contactForce(robot.bodyOf(m.linkIndex("r_foot"))).z();
  EXPECT_NEAR(support, robot.mass() * 9.81, 0.05 * robot.mass() * 9.81);
}

TEST(OdeRobot, StlAndColladaMeshesCollideLikeTheirShape) {
  // The same wedge as STL and as COLLADA, dropped on the ground: it comes to rest on its
  // flat face at z = 0, and a mesh file that is not a mesh is refused naming the file.
  for (const char* file : {"meshes/wedge.stl", "meshes/wedge.dae"}) {
    const RobotModel m = RobotModel::fromUrdfString(
        std::string("<robot name='w'><link name='w'><inertial><mass value='0.5'/><inertia ixx='0.001' "
                    "ixy='0' ixz='0' iyy='0.001' iyz='0' izz='0.001'/></inertial><collision><geometry>"
                    "<mesh filename='") + file + "'/></geometry></collision></link></robot>",
        "w.urdf", kData);
    PhysicsWorld world;
    Eigen::Isometry3d drop = Eigen::Isometry3d::Identity();
    drop.translation().z() = 0.2;
    OdeRobot robot(world, m, drop);
    for (int i = 0; i < 1500; ++i) world.step();
    EXPECT_NEAR(robot.linkPose(0).translation().z(), 0.0, 0.003) << file;
    EXPECT_LT(robot.linkVelocity(0).norm(), 0.01) << file;
  }
  const RobotModel bad = RobotModel::fromUrdfString(
      "<robot name='b'><link name='b'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' "
      "iyy='1' iyz='0' izz='1'/></inertial><collision><geometry><mesh filename='crane.urdf'/>"
      "</geometry></collision></link></robot>",
      "b.urdf", kData);
  PhysicsWorld world;
  try {
    OdeRobot robot(world, bad, Eigen::Isometry3d::Identity());
    FAIL() << "a URDF file loaded as a mesh";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.source(), kData + "/crane.urdf");
  }
}

TEST(OdeRobot, MasslessMovingLinkIsRefused) {
  PhysicsWorld world;
  const RobotModel m = RobotModel::fromUrdfString(
      "<robot name='r'><link name='a'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' "
      "iyy='1' iyz='0' izz='1'/></inertial></link><link name='b'/><joint name='j' type='revolute'>"
      "<parent link='a'/><child link='b'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' "
      "effort='1' velocity='1'/></joint></robot>",
      "r.urdf");
  try {
    OdeRobot robot(world, m, Eigen::Isometry3d::Identity());
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(e.reason().find("link 'b' moves but"), std::string::npos) << e.reason();
  }
}

}  // namespace
}  // namespace ode_humanoid_sim
