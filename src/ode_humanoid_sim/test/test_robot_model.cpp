// URDF -> RobotModel for the project's humanoid and an independently written crane.
#include <gtest/gtest.h>

#include <cmath>

#include "ode_humanoid_sim/robot_model.h"
#include "test_util.h"

namespace ode_humanoid_sim {
namespace {

int actuated(const RobotModel& m) {
  int n = 0;
  for (const JointModel& j : m.joints()) n += j.actuated();
  return n;
}

std::string errorOf(const std::string& xml) {
  try {
    RobotModel::fromUrdfString(xml, "test.urdf", kData);
  } catch (const ModelError& e) {
    EXPECT_EQ(e.source(), "test.urdf");
    return e.reason();
  }
  ADD_FAILURE() << "no ModelError";
  return "";
}

TEST(Humanoid, HasTheIssuesDegreesOfFreedomAndMass) {
  const RobotModel& m = humanoid();
  EXPECT_EQ(m.links().size(), 29u);
  EXPECT_EQ(actuated(m), 20);  // 6 per leg, 3 per arm, 2 in the neck
  // The generator's masses: trunk, neck, head, two arms, two legs.
  EXPECT_NEAR(m.totalMass(), 1.2 + 0.07 + 0.52 + 2 * (0.07 + 0.16 + 0.25) +
                                 2 * (0.07 + 0.14 + 0.40 + 0.30 + 0.13 + 0.17),
              1e-9);
  for (const char* frame : {"base_link", "torso", "l_sole", "r_sole", "gaze",
                            "stereo_left_optical_frame", "stereo_right_optical_frame"})
    EXPECT_GE(m.linkIndex(frame), 0) << frame;
  const JointModel& knee = m.joints()[m.jointIndex("l_knee")];
  EXPECT_EQ(knee.kind, JointKind::kRevolute);
  EXPECT_DOUBLE_EQ(knee.lower, -0.09);
  EXPECT_DOUBLE_EQ(knee.upper, 2.11);
  EXPECT_DOUBLE_EQ(knee.effort, 10);
  EXPECT_DOUBLE_EQ(knee.velocity, 6);
  for (const JointModel& j : m.joints())
    if (j.actuated()) {
      EXPECT_LT(j.lower, j.upper) << j.name;
    }
}

TEST(Humanoid, StandsAboutSixtyCentimetresWithAStereoBaselineOfSeven) {
  const RobotModel& m = humanoid();
  const auto poses = m.forwardKinematics({});
  const Eigen::Vector3d l_sole = poses[m.linkIndex("l_sole")].translation();
  const Eigen::Vector3d r_sole = poses[m.linkIndex("r_sole")].translation();
  EXPECT_NEAR(l_sole.z(), -(0.100 + 0.103 + 0.046), 1e-9);
  EXPECT_NEAR(l_sole.y(), -r_sole.y(), 1e-12);
  const double head_top = poses[m.linkIndex("head")].translation().z() + 0.06 + 0.06;
  EXPECT_NEAR(head_top - l_sole.z(), 0.6, 0.05);
  const Eigen::Isometry3d left = poses[m.linkIndex("stereo_left_optical_frame")];
  const Eigen::Isometry3d right = poses[m.linkIndex("stereo_right_optical_frame")];
  EXPECT_NEAR((left.translation() - right.translation()).norm(), 0.07, 1e-9);
  // REP-103 optical frame: z forward, x right, y down.
  EXPECT_TRUE((left.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_TRUE((left.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY(), 1e-9));
  EXPECT_TRUE((left.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
}

TEST(Humanoid, ForwardKinematicsBendsTheKneeBackwards) {
  const RobotModel& m = humanoid();
  std::vector<double> q(m.joints().size(), 0.0);
  q[m.jointIndex("l_knee")] = M_PI / 2;
  const auto poses = m.forwardKinematics(q);
  const Eigen::Vector3d knee = poses[m.linkIndex("l_shin")].translation();
  const Eigen::Vector3d ankle = poses[m.linkIndex("l_ankle_link")].translation();
  EXPECT_NEAR(ankle.x() - knee.x(), -0.103, 1e-9);  // shin points backwards
  EXPECT_NEAR(ankle.z(), knee.z(), 1e-9);
}

TEST(Crane, JointKindsLimitsAndRotatedInertia) {
  const RobotModel m = RobotModel::fromUrdfFile(kData + "/crane.urdf");
  ASSERT_EQ(m.links().size(), 4u);
  ASSERT_EQ(m.joints().size(), 3u);
  EXPECT_EQ(actuated(m), 2);
  EXPECT_EQ(m.joints()[m.jointIndex("slew")].kind, JointKind::kContinuous);
  const JointModel& trolley = m.joints()[m.jointIndex("trolley_travel")];
  EXPECT_EQ(trolley.kind, JointKind::kPrismatic);
  EXPECT_DOUBLE_EQ(trolley.upper, 0.5);
  EXPECT_DOUBLE_EQ(trolley.effort, 100);
  EXPECT_DOUBLE_EQ(m.totalMass(), 25.5);
  // The jib's principal axes are turned a quarter about z: 0.1 along x, 1 along y.
  const Eigen::Matrix3d i = m.links()[m.linkIndex("jib")].inertia;
  EXPECT_NEAR(i(0, 0), 0.1, 1e-9);
  EXPECT_NEAR(i(1, 1), 1.0, 1e-9);
  EXPECT_NEAR(i(2, 2), 1.05, 1e-9);
  EXPECT_NEAR(i(0, 1), 0.0, 1e-9);
  const CollisionShape& mesh = m.links()[m.linkIndex("trolley")].collisions.at(0);
  EXPECT_EQ(mesh.kind, CollisionShape::Kind::kMesh);
  EXPECT_EQ(mesh.mesh_file, kData + "/meshes/wedge.stl");
}

TEST(Crane, PackageMeshPathsUseTheResolver) {
  std::string xml = R"(<robot name="r"><link name="a"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><mesh filename="package://crane_description/meshes/wedge.stl"/></geometry>
    </collision></link></robot>)";
  const RobotModel m = RobotModel::fromUrdfString(
      xml, "r.urdf", ".", [](const std::string& pkg) { return pkg == "crane_description" ? kData : ""; });
  EXPECT_EQ(m.links()[0].collisions.at(0).mesh_file, kData + "/meshes/wedge.stl");
  const std::string reason = [&] {
    try {
      RobotModel::fromUrdfString(xml, "r.urdf", ".", [](const std::string&) { return std::string(); });
    } catch (const ModelError& e) {
      return e.reason();
    }
    return std::string();
  }();
  EXPECT_NE(reason.find("package 'crane_description' not found"), std::string::npos) << reason;
}

TEST(BadUrdf, ErrorsNameTheFileAndTheReason) {
  EXPECT_NE(errorOf("<robot name='x'><link name='a'>").find("not a valid URDF"), std::string::npos);
  const std::string missing = errorOf(
      "<robot name='x'><link name='a'><collision><geometry><mesh filename='meshes/none.stl'/>"
      "</geometry></collision></link></robot>");
  EXPECT_NE(missing.find("mesh file " + kData + "/meshes/none.stl"), std::string::npos) << missing;
  EXPECT_NE(missing.find("link 'a'"), std::string::npos) << missing;
  EXPECT_NE(errorOf("<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='floating'>"
                    "<parent link='a'/><child link='b'/></joint></robot>")
                .find("not supported"),
            std::string::npos);
  EXPECT_NE(errorOf("<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'>"
                    "<parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
                    "<limit lower='0' upper='1' effort='0' velocity='1'/></joint></robot>")
                .find("effort"),
            std::string::npos);
  try {
    RobotModel::fromUrdfFile("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/robot.urdf");
  }
}

}  // namespace
}  // namespace ode_humanoid_sim
