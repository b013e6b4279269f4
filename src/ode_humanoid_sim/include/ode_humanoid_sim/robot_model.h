// A robot as the simulator needs it, read from URDF with urdfdom (ROS-free).
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ril_common/input_error.h"

namespace ode_humanoid_sim {

using ModelError = ril_common::InputError;  // a bad URDF or mesh

struct CollisionShape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: x y z; cylinder: radius, length; sphere: radius
  std::string mesh_file;                           // resolved path of a mesh
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
};

struct LinkModel {
  std::string name;
  double mass = 0.0;  // kg; 0: a massless frame
  Eigen::Vector3d com = Eigen::Vector3d::Zero();           // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       // about the COM, link axes
  std::vector<CollisionShape> collisions;
};

enum class JointKind { kRevolute, kContinuous, kPrismatic, kFixed };

struct JointModel {
  std::string name;
  JointKind kind = JointKind::kFixed;
  int parent = -1;  // link indices
  int child = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in the parent frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();             // in the child frame
  double lower = 0.0, upper = 0.0;  // rad or m (continuous: unbounded)
  double effort = 0.0;              // N m or N
  double velocity = 0.0;            // rad/s or m/s
  double damping = 0.0;             // N m s/rad or N s/m
  bool actuated() const { return kind != JointKind::kFixed; }
};

// Finds a ROS package's folder for "package://NAME/..." mesh paths; empty if unknown.
using PackageResolver = std::function<std::string(const std::string& package)>;

// Looks NAME up in the folders of $ROS_PACKAGE_PATH (a folder NAME with a package.xml).
std::string findInRosPackagePath(const std::string& package);

class RobotModel {
 public:
  // Throw ModelError naming the file and what is wrong (malformed XML, a missing mesh, an
  // unsupported joint type, a link without mass in a moving part, ...).
  static RobotModel fromUrdfFile(const std::string& path,
                                 const PackageResolver& resolve = findInRosPackagePath);
  static RobotModel fromUrdfString(const std::string& xml, const std::string& source,
                                   const std::string& base_dir = ".",
                                   const PackageResolver& resolve = findInRosPackagePath);

  const std::string& name() const { return name_; }
  const std::vector<LinkModel>& links() const { return links_; }
  const std::vector<JointModel>& joints() const { return joints_; }
  int root() const { return root_; }
  int linkIndex(const std::string& name) const;   // -1 if none
  int jointIndex(const std::string& name) const;  // -1 if none
  double totalMass() const;

  // Poses of all links in the root frame for joint positions q (by joint index; fixed and
  // missing joints are 0).
  std::vector<Eigen::Isometry3d> forwardKinematics(const std::vector<double>& q) const;

 private:
  std::string name_;
  std::vector<LinkModel> links_;
  std::vector<JointModel> joints_;  // in an order where every parent comes first
  int root_ = 0;
};

}  // namespace ode_humanoid_sim
