#include "ode_humanoid_sim/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <queue>
#include <sstream>

namespace ode_humanoid_sim {
namespace {

namespace fs = std::filesystem;

// Collects what urdfdom reports through console_bridge while one model is parsed.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_ += (errors_.empty() ? "" : "; ") + text;
  }
  const std::string& errors() const { return errors_; }

 private:
  std::string errors_;
};

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

std::string resolveMesh(const std::string& uri, const std::string& base_dir,
                        const PackageResolver& resolve, const std::string& source,
                        const std::string& link) {
  std::string path;
  const std::string package_prefix = "package://", file_prefix = "file://";
  if (uri.rfind(package_prefix, 0) == 0) {
    const std::string rest = uri.substr(package_prefix.size());
    const std::string package = rest.substr(0, rest.find('/'));
    const std::string dir = resolve ? resolve(package) : "";
    if (dir.empty())
      throw ModelError(source, "link '" + link + "': mesh " + uri + ": package '" + package +
                                   "' not found (is it on ROS_PACKAGE_PATH?)");
    path = dir + rest.substr(package.size());
  } else if (uri.rfind(file_prefix, 0) == 0) {
    path = uri.substr(file_prefix.size());
  } else {
    path = fs::path(uri).is_absolute() ? uri : (fs::path(base_dir) / uri).string();
  }
  if (!fs::is_regular_file(path))
    throw ModelError(source, "link '" + link + "': mesh file " + path + " (from " + uri +
                                 ") does not exist");
  return path;
}

CollisionShape shapeOf(const urdf::Collision& c, const std::string& base_dir,
                       const PackageResolver& resolve, const std::string& source,
                       const std::string& link) {
  CollisionShape s;
  s.origin = toEigen(c.origin);
  if (!c.geometry) throw ModelError(source, "link '" + link + "': collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.kind = CollisionShape::Kind::kBox;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.kind = CollisionShape::Kind::kCylinder;
      s.size = Eigen::Vector3d(y.radius, y.length, 0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.kind = CollisionShape::Kind::kSphere;
      s.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(*c.geometry).radius, 0, 0);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      s.kind = CollisionShape::Kind::kMesh;
      s.mesh_file = resolveMesh(m.filename, base_dir, resolve, source, link);
      s.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      break;
    }
  }
  return s;
}

}  // namespace

std::string findInRosPackagePath(const std::string& package) {
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (!env) return "";
  std::stringstream dirs(env);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty() || !fs::is_directory(dir)) continue;
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied);
         it != fs::recursive_directory_iterator(); ++it) {
      if (it.depth() > 3) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_directory() && it->path().filename() == package &&
          fs::is_regular_file(it->path() / "package.xml"))
        return it->path().string();
    }
  }
  return "";
}

RobotModel RobotModel::fromUrdfFile(const std::string& path, const PackageResolver& resolve) {
  std::ifstream in(path);
  if (!in) throw ModelError(path, "cannot open the URDF file");
  std::stringstream xml;
  xml << in.rdbuf();
  return fromUrdfString(xml.str(), path, fs::path(path).parent_path().string(), resolve);
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& source,
                                      const std::string& base_dir, const PackageResolver& resolve) {
  urdf::ModelInterfaceSharedPtr urdf;
  {
    static std::mutex console_mutex;  // console_bridge's handler is global
    std::lock_guard<std::mutex> lock(console_mutex);
    CapturedLog log;
    urdf = urdf::parseURDF(xml);
    if (!urdf)
      throw ModelError(source, "not a valid URDF: " +
                                   (log.errors().empty() ? std::string("parse error") : log.errors()));
  }
  RobotModel model;
  model.name_ = urdf->getName();
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw ModelError(source, "the URDF has no root link");

  // Breadth-first from the root, so every joint's parent link comes before its child.
  std::queue<urdf::LinkConstSharedPtr> pending;
  pending.push(root);
  while (!pending.empty()) {
    const urdf::LinkConstSharedPtr l = pending.front();
    pending.pop();
    LinkModel link;
    link.name = l->name;
    if (l->inertial) {
      const urdf::Inertial& in = *l->inertial;
      if (in.mass < 0) throw ModelError(source, "link '" + l->name + "': negative mass");
      link.mass = in.mass;
      const Eigen::Isometry3d frame = toEigen(in.origin);
      link.com = frame.translation();
      Eigen::Matrix3d i;
      i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      link.inertia = frame.linear() * i * frame.linear().transpose();  // into the link axes
    }
    for (const urdf::CollisionSharedPtr& c : l->collision_array)
      link.collisions.push_back(shapeOf(*c, base_dir, resolve, source, l->name));
    const int index = static_cast<int>(model.links_.size());
    model.links_.push_back(std::move(link));
    if (const urdf::JointConstSharedPtr j = l->parent_joint) {
      JointModel joint;
      joint.name = j->name;
      joint.parent = model.linkIndex(j->parent_link_name);
      joint.child = index;
      joint.origin = toEigen(j->parent_to_joint_origin_transform);
      joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      switch (j->type) {
        case urdf::Joint::REVOLUTE: joint.kind = JointKind::kRevolute; break;
        case urdf::Joint::CONTINUOUS: joint.kind = JointKind::kContinuous; break;
        case urdf::Joint::PRISMATIC: joint.kind = JointKind::kPrismatic; break;
        case urdf::Joint::FIXED: joint.kind = JointKind::kFixed; break;
        default:
          throw ModelError(source, "joint '" + j->name +
                                       "': type floating/planar is not supported (expected "
                                       "revolute, continuous, prismatic or fixed)");
      }
      if (joint.actuated()) {
        if (joint.axis.norm() < 1e-9) throw ModelError(source, "joint '" + j->name + "': zero axis");
        joint.axis.normalize();
        if (j->limits) {
          joint.lower = j->limits->lower;
          joint.upper = j->limits->upper;
          joint.effort = j->limits->effort;
          joint.velocity = j->limits->velocity;
        }
        if (joint.kind != JointKind::kContinuous && joint.lower > joint.upper)
          throw ModelError(source, "joint '" + j->name + "': lower limit above upper limit");
        if (joint.effort <= 0)
          throw ModelError(source, "joint '" + j->name + "': needs <limit effort> > 0 to be driven");
        if (j->dynamics) joint.damping = j->dynamics->damping;
      }
      model.joints_.push_back(joint);
    }
    for (const urdf::LinkSharedPtr& child : l->child_links) pending.push(child);
  }
  return model;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::jointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

double RobotModel::totalMass() const {
  double m = 0;
  for (const LinkModel& l : links_) m += l.mass;
  return m;
}

std::vector<Eigen::Isometry3d> RobotModel::forwardKinematics(const std::vector<double>& q) const {
  std::vector<Eigen::Isometry3d> poses(links_.size(), Eigen::Isometry3d::Identity());
  for (size_t j = 0; j < joints_.size(); ++j) {
    const JointModel& joint = joints_[j];
    const double value = j < q.size() ? q[j] : 0.0;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (joint.kind == JointKind::kRevolute || joint.kind == JointKind::kContinuous)
      motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
    else if (joint.kind == JointKind::kPrismatic)
      motion.translation() = value * joint.axis;
    poses[joint.child] = poses[joint.parent] * joint.origin * motion;
  }
  return poses;
}

}  // namespace ode_humanoid_sim
