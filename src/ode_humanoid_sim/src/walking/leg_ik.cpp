#include "ode_humanoid_sim/leg_ik.h"

#include <algorithm>
#include <cmath>

namespace ode_humanoid_sim {
namespace {

Eigen::Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rotY(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() < 1e-9; }
bool below(const Eigen::Vector3d& offset) { return offset.head<2>().norm() < 1e-9; }

}  // namespace

const char* toString(IkStatus status) {
  switch (status) {
    case IkStatus::kExact: return "exact";
    case IkStatus::kJointLimits: return "joint limits";
    case IkStatus::kOutOfReach: return "out of reach";
  }
  return "?";
}

LegKinematics::LegKinematics(const RobotModel& model, int side) : side_(side) {
  const std::string prefix = side == 0 ? "l_" : "r_";
  static const char* kNames[6] = {"hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"};
  static const Eigen::Vector3d kAxes[6] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                           Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  const auto fail = [&](const std::string& why) {
    throw ModelError(model.name(), "leg inverse kinematics: " + why);
  };
  for (int i = 0; i < 6; ++i) {
    const std::string name = prefix + kNames[i];
    joint_[i] = model.jointIndex(name);
    if (joint_[i] < 0) fail("no joint '" + name + "'");
    const JointModel& j = model.joints()[joint_[i]];
    if (j.kind != JointKind::kRevolute) fail("joint '" + name + "' is not revolute");
    if (!near(j.axis, kAxes[i])) fail("joint '" + name + "' does not turn about its expected axis");
    if (!j.origin.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9))
      fail("joint '" + name + "' is rotated at zero angle");
    if (i > 0 && j.parent != model.joints()[joint_[i - 1]].child)
      fail("joint '" + name + "' does not follow '" + prefix + kNames[i - 1] + "'");
    lower_[i] = j.lower;
    upper_[i] = j.upper;
  }
  const auto origin = [&](int i) { return model.joints()[joint_[i]].origin.translation(); };
  if (model.joints()[joint_[0]].parent != model.root()) fail("the hip yaw joint is not on the base");
  hip_ = origin(0);
  if (!near(origin(1), Eigen::Vector3d::Zero()) || !near(origin(2), Eigen::Vector3d::Zero()))
    fail("the hip axes do not intersect");
  if (!below(origin(3)) || !below(origin(4)) || !near(origin(5), Eigen::Vector3d::Zero()))
    fail("knee and ankle are not straight below the hip, or the ankle axes do not intersect");
  thigh_ = -origin(3).z();
  shin_ = -origin(4).z();
  const int sole = model.jointIndex(prefix + "sole_joint");
  if (sole < 0 || model.joints()[sole].parent != model.joints()[joint_[5]].child)
    fail("no fixed joint '" + prefix + "sole_joint' on the foot");
  const Eigen::Isometry3d& s = model.joints()[sole].origin;
  if (!s.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9) ||
      !below(s.translation()))
    fail("the sole is not straight below the ankle");
  ankle_to_sole_ = -s.translation().z();
  if (thigh_ <= 0 || shin_ <= 0 || ankle_to_sole_ < 0) fail("the leg segments must point down");
}

Eigen::Isometry3d LegKinematics::soleInBase(const LegAngles& q) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = hip_;
  t.linear() = rotZ(q[0]) * rotX(q[1]) * rotY(q[2]);
  t.translate(Eigen::Vector3d(0, 0, -thigh_));
  t.rotate(rotY(q[3]));
  t.translate(Eigen::Vector3d(0, 0, -shin_));
  t.rotate(rotY(q[4]) * rotX(q[5]));
  t.translate(Eigen::Vector3d(0, 0, -ankle_to_sole_));
  return t;
}

LegIkResult LegKinematics::solve(const Eigen::Isometry3d& base, const Eigen::Isometry3d& sole) const {
  LegIkResult out;
  const double a = thigh_, b = shin_;
  const Eigen::Vector3d hip = base * hip_;
  const Eigen::Matrix3d& r_foot = sole.linear();
  const Eigen::Vector3d ankle = sole * Eigen::Vector3d(0, 0, ankle_to_sole_);
  // The hip seen from the ankle, in the foot's axes.
  const Eigen::Vector3d r = r_foot.transpose() * (hip - ankle);
  const double c = std::max(r.norm(), 1e-9);
  const double cos_knee = (c * c - a * a - b * b) / (2 * a * b);
  double knee;
  if (cos_knee >= 1.0) {  // stretched; beyond reach if further than rounding error
    knee = 0.0;
    if (c - (a + b) > 1e-9) out.status = IkStatus::kOutOfReach;
  } else if (cos_knee <= -1.0) {
    knee = M_PI;
    if (std::abs(a - b) - c > 1e-9) out.status = IkStatus::kOutOfReach;
  } else {
    knee = std::acos(cos_knee);
  }
  const double alpha = std::asin(std::clamp(a / c * std::sin(M_PI - knee), -1.0, 1.0));
  double roll = std::atan2(r.y(), r.z());
  if (roll > M_PI / 2) roll -= M_PI;
  else if (roll < -M_PI / 2) roll += M_PI;
  const double pitch =
      -std::atan2(r.x(), (r.z() >= 0 ? 1.0 : -1.0) * std::hypot(r.y(), r.z())) - alpha;
  // The hip's rotation, R = Rz(yaw) Rx(roll) Ry(pitch), in the base frame.
  const Eigen::Matrix3d h = base.linear().transpose() * r_foot * rotX(-roll) * rotY(-pitch - knee);
  const double yaw = std::atan2(-h(0, 1), h(1, 1));
  const double hip_roll = std::atan2(h(2, 1), -h(0, 1) * std::sin(yaw) + h(1, 1) * std::cos(yaw));
  const double hip_pitch = std::atan2(-h(2, 0), h(2, 2));
  out.q = {yaw, hip_roll, hip_pitch, knee, pitch, roll};
  if (out.status == IkStatus::kExact) {
    for (int i = 0; i < 6; ++i) {
      const double excess = std::max(lower_[i] - out.q[i], out.q[i] - upper_[i]);
      if (excess > 1e-9) {
        out.status = IkStatus::kJointLimits;
        out.limit_joint = i;
        out.limit_excess = excess;
        break;
      }
    }
  }
  return out;
}

}  // namespace ode_humanoid_sim
