#include "ode_humanoid_sim/physics.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cmath>
#include <mutex>

namespace ode_humanoid_sim {
namespace {

void initOde() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

void toOde(const Eigen::Matrix3d& r, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[i * 4 + j] = r(i, j);
    out[i * 4 + 3] = 0;
  }
}

Eigen::Matrix3d fromOde(const dReal* r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i * 4 + j];
  return m;
}

Eigen::Isometry3d bodyPose(dBodyID body) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const dReal* p = dBodyGetPosition(body);
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  t.linear() = fromOde(dBodyGetRotation(body));
  return t;
}

void setBodyPose(dBodyID body, const Eigen::Isometry3d& t) {
  dBodySetPosition(body, t.translation().x(), t.translation().y(), t.translation().z());
  dMatrix3 r;
  toOde(t.linear(), r);
  dBodySetRotation(body, r);
  dBodySetLinearVel(body, 0, 0, 0);
  dBodySetAngularVel(body, 0, 0, 0);
}

bool isHinge(JointKind k) { return k == JointKind::kRevolute || k == JointKind::kContinuous; }

}  // namespace

PhysicsWorld::PhysicsWorld(const PhysicsOptions& options) : options_(options) {
  initOde();
  dRandSetSeed(options.solver_seed);
  world_ = dWorldCreate();
  dWorldSetGravity(world_, options.gravity.x(), options.gravity.y(), options.gravity.z());
  dWorldSetERP(world_, options.erp);
  dWorldSetCFM(world_, options.cfm);
  dWorldSetQuickStepNumIterations(world_, options.solver_iterations);
  dWorldSetContactSurfaceLayer(world_, 0.0005);
  robot_space_ = dSimpleSpaceCreate(nullptr);  // few geoms; simple spaces keep a fixed order
  static_space_ = dHashSpaceCreate(nullptr);
  dCreatePlane(static_space_, 0, 0, 1, 0);
  contacts_ = dJointGroupCreate(0);
}

PhysicsWorld::~PhysicsWorld() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(robot_space_);
  dSpaceDestroy(static_space_);
  dWorldDestroy(world_);
}

void PhysicsWorld::addStaticBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size) {
  const dGeomID g = dCreateBox(static_space_, size.x(), size.y(), size.z());
  dGeomSetPosition(g, pose.translation().x(), pose.translation().y(), pose.translation().z());
  dMatrix3 r;
  toOde(pose.linear(), r);
  dGeomSetRotation(g, r);
}

void PhysicsWorld::excludePair(dBodyID a, dBodyID b) {
  excluded_.insert(std::minmax(a, b));
}

void PhysicsWorld::nearCallback(void* data, dGeomID a, dGeomID b) {
  static_cast<PhysicsWorld*>(data)->collide(a, b);
}

void PhysicsWorld::collide(dGeomID a, dGeomID b) {
  const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (ba == bb) return;
  if (ba && bb && (dAreConnectedExcluding(ba, bb, dJointTypeContact) ||
                   excluded_.count(std::minmax(ba, bb))))
    return;
  std::vector<dContact> contact(options_.max_contacts);
  const int n = dCollide(a, b, options_.max_contacts, &contact[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    dContact& c = contact[i];
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = options_.friction;
    c.surface.soft_erp = options_.contact_erp;
    c.surface.soft_cfm = options_.contact_cfm;
    const dJointID j = dJointCreateContact(world_, contacts_, &c);
    dJointAttach(j, ba, bb);
    feedback_.push_back(std::make_unique<Contact>(Contact{ba, bb, {}}));
    dJointSetFeedback(j, &feedback_.back()->feedback);
  }
}

void PhysicsWorld::step() {
  feedback_.clear();
  dSpaceCollide(robot_space_, this, &nearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space_), reinterpret_cast<dGeomID>(static_space_),
                 this, &nearCallback);
  dWorldQuickStep(world_, options_.step);
  dJointGroupEmpty(contacts_);
  time_ += options_.step;
}

Eigen::Vector3d PhysicsWorld::contactForce(dBodyID body) const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& c : feedback_) {
    if (c->first == body) f += Eigen::Vector3d(c->feedback.f1[0], c->feedback.f1[1], c->feedback.f1[2]);
    if (c->second == body) f += Eigen::Vector3d(c->feedback.f2[0], c->feedback.f2[1], c->feedback.f2[2]);
  }
  return f;
}

OdeRobot::OdeRobot(PhysicsWorld& world, const RobotModel& model, const Eigen::Isometry3d& root_pose,
                   const std::vector<double>& q0, const ServoOptions& servo)
    : world_(world), model_(model), servo_(servo) {
  const auto& links = model_.links();
  const auto& joints = model_.joints();
  // Lump links joined by fixed joints: a body starts at the root and at every moving joint.
  body_of_link_.assign(links.size(), -1);
  std::vector<int> body_root;  // body -> its first link
  std::vector<Eigen::Isometry3d> link_in_root(links.size(), Eigen::Isometry3d::Identity());
  body_of_link_[model_.root()] = 0;
  body_root.push_back(model_.root());
  for (const JointModel& j : joints) {
    if (j.actuated()) {
      body_of_link_[j.child] = static_cast<int>(body_root.size());
      body_root.push_back(j.child);
    } else {
      body_of_link_[j.child] = body_of_link_[j.parent];
      link_in_root[j.child] = link_in_root[j.parent] * j.origin;
    }
  }
  const std::vector<Eigen::Isometry3d> zero_pose = model_.forwardKinematics({});
  link_in_body_.resize(links.size());
  for (size_t b = 0; b < body_root.size(); ++b) {
    double mass = 0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    for (size_t l = 0; l < links.size(); ++l) {
      if (body_of_link_[l] != static_cast<int>(b)) continue;
      mass += links[l].mass;
      com += links[l].mass * (link_in_root[l] * links[l].com);
    }
    if (mass <= 0)
      throw ModelError(model_.name(), "link '" + links[body_root[b]].name +
                                          "' moves but it and the links fixed to it have no mass");
    com /= mass;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (size_t l = 0; l < links.size(); ++l) {
      if (body_of_link_[l] != static_cast<int>(b)) continue;
      const Eigen::Matrix3d r = link_in_root[l].linear();
      const Eigen::Vector3d d = link_in_root[l] * links[l].com - com;
      inertia += r * links[l].inertia * r.transpose() +
                 links[l].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      link_in_body_[l] = Eigen::Translation3d(-com) * link_in_root[l];
    }
    dMass m;
    dMassSetParameters(&m, mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2),
                       inertia(0, 1), inertia(0, 2), inertia(1, 2));
    if (!dMassCheck(&m))
      throw ModelError(model_.name(), "link '" + links[body_root[b]].name +
                                          "': the inertia is not physical (positive definite, "
                                          "triangle inequality)");
    const dBodyID body = dBodyCreate(world_.world());
    dBodySetMass(body, &m);
    // Body frame: the lumped COM, with the axes of the body's first link.
    setBodyPose(body, root_pose * zero_pose[body_root[b]] * Eigen::Translation3d(com));
    bodies_.push_back(body);
  }
  // Collision geometry, offset from the body's COM frame.
  for (size_t l = 0; l < links.size(); ++l) {
    for (const CollisionShape& s : links[l].collisions) {
      dGeomID g = nullptr;
      switch (s.kind) {
        case CollisionShape::Kind::kBox:
          g = dCreateBox(world_.robotSpace(), s.size.x(), s.size.y(), s.size.z());
          break;
        case CollisionShape::Kind::kCylinder:
          g = dCreateCylinder(world_.robotSpace(), s.size.x(), s.size.y());
          break;
        case CollisionShape::Kind::kSphere:
          g = dCreateSphere(world_.robotSpace(), s.size.x());
          break;
        case CollisionShape::Kind::kMesh: {
          Assimp::Importer importer;
          // Vertices in the link frame as written (assimp would turn a Z-up COLLADA file Y-up).
          importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
          const aiScene* scene = importer.ReadFile(
              s.mesh_file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                               aiProcess_PreTransformVertices);
          if (!scene || scene->mNumMeshes == 0)
            throw ModelError(s.mesh_file, std::string("cannot load the mesh of link '") +
                                              links[l].name + "': " + importer.GetErrorString());
          std::vector<float>& v = mesh_vertices_.emplace_back();
          std::vector<dTriIndex>& idx = mesh_indices_.emplace_back();
          for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
            const aiMesh* mesh = scene->mMeshes[m];
            const dTriIndex base = static_cast<dTriIndex>(v.size() / 3);
            for (unsigned k = 0; k < mesh->mNumVertices; ++k)
              for (int a = 0; a < 3; ++a)
                v.push_back(static_cast<float>(mesh->mVertices[k][a] * s.mesh_scale[a]));
            for (unsigned f = 0; f < mesh->mNumFaces; ++f)
              if (mesh->mFaces[f].mNumIndices == 3)
                for (int a = 0; a < 3; ++a) idx.push_back(base + mesh->mFaces[f].mIndices[a]);
          }
          if (idx.empty()) throw ModelError(s.mesh_file, "the mesh has no triangles");
          const dTriMeshDataID data = dGeomTriMeshDataCreate();
          dGeomTriMeshDataBuildSingle(data, v.data(), 3 * sizeof(float), v.size() / 3, idx.data(),
                                      idx.size(), 3 * sizeof(dTriIndex));
          meshes_.push_back(data);
          g = dCreateTriMesh(world_.robotSpace(), data, nullptr, nullptr, nullptr);
          break;
        }
      }
      dGeomSetBody(g, bodies_[body_of_link_[l]]);
      const Eigen::Isometry3d offset = link_in_body_[l] * s.origin;
      dGeomSetOffsetPosition(g, offset.translation().x(), offset.translation().y(),
                             offset.translation().z());
      dMatrix3 r;
      toOde(offset.linear(), r);
      dGeomSetOffsetRotation(g, r);
      geoms_.push_back(g);
    }
  }
  // Joints, created in the zero posture, which ODE takes as the zero angle.
  ode_joint_of_.assign(joints.size(), -1);
  servo_feedback_.resize(joints.size());
  for (size_t i = 0; i < joints.size(); ++i) {
    const JointModel& j = joints[i];
    if (!j.actuated()) continue;
    const dBodyID parent = bodies_[body_of_link_[j.parent]], child = bodies_[body_of_link_[j.child]];
    const Eigen::Isometry3d frame = root_pose * zero_pose[j.child];
    const Eigen::Vector3d axis = frame.linear() * j.axis, at = frame.translation();
    dJointID oj;
    if (isHinge(j.kind)) {
      oj = dJointCreateHinge(world_.world(), nullptr);
      dJointAttach(oj, child, parent);  // ODE measures body 1 against body 2
      dJointSetHingeAnchor(oj, at.x(), at.y(), at.z());
      dJointSetHingeAxis(oj, axis.x(), axis.y(), axis.z());
      if (j.kind == JointKind::kRevolute) {
        dJointSetHingeParam(oj, dParamLoStop, j.lower);
        dJointSetHingeParam(oj, dParamHiStop, j.upper);
      }
      dJointSetHingeParam(oj, dParamFMax, j.effort);
    } else {
      oj = dJointCreateSlider(world_.world(), nullptr);
      dJointAttach(oj, child, parent);
      dJointSetSliderAxis(oj, axis.x(), axis.y(), axis.z());
      dJointSetSliderParam(oj, dParamLoStop, j.lower);
      dJointSetSliderParam(oj, dParamHiStop, j.upper);
      dJointSetSliderParam(oj, dParamFMax, j.effort);
    }
    dJointSetFeedback(oj, &servo_feedback_[i]);
    ode_joint_of_[i] = static_cast<int>(ode_joints_.size());
    ode_joints_.push_back(oj);
  }
  targets_.assign(joints.size(), 0.0);
  unwrapped_.assign(joints.size(), 0.0);
  if (!q0.empty()) {
    place(root_pose, q0);
    setTargets(q0);
  }
}

OdeRobot::~OdeRobot() {
  for (dGeomID g : geoms_) dGeomDestroy(g);
  for (dTriMeshDataID d : meshes_) dGeomTriMeshDataDestroy(d);
  for (dJointID j : ode_joints_) dJointDestroy(j);
  for (dBodyID b : bodies_) dBodyDestroy(b);
}

double OdeRobot::mass() const {
  double total = 0;
  for (dBodyID b : bodies_) {
    dMass m;
    dBodyGetMass(b, &m);
    total += m.mass;
  }
  return total;
}

void OdeRobot::setTargets(const std::vector<double>& q) {
  const auto& joints = model_.joints();
  for (size_t i = 0; i < joints.size() && i < q.size(); ++i) {
    if (!joints[i].actuated()) continue;
    targets_[i] = joints[i].kind == JointKind::kContinuous
                      ? q[i]
                      : std::clamp(q[i], joints[i].lower, joints[i].upper);
  }
}

void OdeRobot::driveServos() {
  const auto& joints = model_.joints();
  const std::vector<double> q = positions(), qd = velocities();
  for (size_t i = 0; i < joints.size(); ++i) {
    if (ode_joint_of_[i] < 0) continue;
    const JointModel& j = joints[i];
    const dJointID oj = ode_joints_[ode_joint_of_[i]];
    const double limit = j.velocity > 0 ? j.velocity : 1e3;
    const double v = std::clamp(servo_.gain * (targets_[i] - q[i]), -limit, limit);
    const double damping = -j.damping * qd[i];
    if (isHinge(j.kind)) {
      dJointSetHingeParam(oj, dParamVel, v);
      dJointAddHingeTorque(oj, damping);
    } else {
      dJointSetSliderParam(oj, dParamVel, v);
      dJointAddSliderForce(oj, damping);
    }
  }
}

std::vector<double> OdeRobot::positions() const {
  std::vector<double> q(model_.joints().size(), 0.0);
  for (size_t i = 0; i < q.size(); ++i) {
    if (ode_joint_of_[i] < 0) continue;
    const dJointID oj = ode_joints_[ode_joint_of_[i]];
    const JointKind kind = model_.joints()[i].kind;
    if (kind == JointKind::kContinuous) {
      // ODE wraps the angle to (-pi, pi]; count the turns since the last reading.
      double& last = unwrapped_[i];
      last += std::remainder(dJointGetHingeAngle(oj) - last, 2 * M_PI);
      q[i] = last;
    } else {
      q[i] = kind == JointKind::kRevolute ? dJointGetHingeAngle(oj) : dJointGetSliderPosition(oj);
    }
  }
  return q;
}

std::vector<double> OdeRobot::velocities() const {
  std::vector<double> qd(model_.joints().size(), 0.0);
  for (size_t i = 0; i < qd.size(); ++i) {
    if (ode_joint_of_[i] < 0) continue;
    const dJointID oj = ode_joints_[ode_joint_of_[i]];
    qd[i] = isHinge(model_.joints()[i].kind) ? dJointGetHingeAngleRate(oj)
                                             : dJointGetSliderPositionRate(oj);
  }
  return qd;
}

std::vector<double> OdeRobot::efforts() const {
  std::vector<double> e(model_.joints().size(), 0.0);
  for (size_t i = 0; i < e.size(); ++i) {
    if (ode_joint_of_[i] < 0) continue;
    const JointModel& j = model_.joints()[i];
    const Eigen::Vector3d axis = linkPose(j.child).linear() * j.axis;
    const dReal* v = isHinge(j.kind) ? servo_feedback_[i].t2 : servo_feedback_[i].f2;
    e[i] = axis.dot(Eigen::Vector3d(v[0], v[1], v[2]));
  }
  return e;
}

void OdeRobot::jointWrenchOnChild(int joint, Eigen::Vector3d* force, Eigen::Vector3d* torque) const {
  // Attached (child, parent): ODE's body 1 is the child.
  const dJointFeedback& fb = servo_feedback_[joint];
  *force = Eigen::Vector3d(fb.f1[0], fb.f1[1], fb.f1[2]);
  *torque = Eigen::Vector3d(fb.t1[0], fb.t1[1], fb.t1[2]);
}

Eigen::Isometry3d OdeRobot::linkPose(int link) const {
  return bodyPose(bodies_[body_of_link_[link]]) * link_in_body_[link];
}

Eigen::Vector3d OdeRobot::linkVelocity(int link) const {
  const Eigen::Vector3d origin = linkPose(link).translation();
  dVector3 v;
  dBodyGetPointVel(bodies_[body_of_link_[link]], origin.x(), origin.y(), origin.z(), v);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Matrix3d OdeRobot::bodyInertiaWorld(int link) const {
  const dBodyID b = bodies_[body_of_link_[link]];
  dMass m;
  dBodyGetMass(b, &m);
  const Eigen::Matrix3d r = fromOde(dBodyGetRotation(b));
  return r * fromOde(m.I) * r.transpose();
}

Eigen::Vector3d OdeRobot::bodyCom(int link) const {
  const dReal* p = dBodyGetPosition(bodies_[body_of_link_[link]]);
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

void OdeRobot::place(const Eigen::Isometry3d& root_pose, const std::vector<double>& q) {
  const std::vector<Eigen::Isometry3d> poses = model_.forwardKinematics(q);
  std::vector<bool> placed(bodies_.size(), false);
  for (size_t l = 0; l < poses.size(); ++l) {
    const int b = body_of_link_[l];
    if (placed[b]) continue;
    setBodyPose(bodies_[b], root_pose * poses[l] * link_in_body_[l].inverse());
    placed[b] = true;
  }
  for (size_t j = 0; j < unwrapped_.size(); ++j) unwrapped_[j] = j < q.size() ? q[j] : 0.0;
}

}  // namespace ode_humanoid_sim
