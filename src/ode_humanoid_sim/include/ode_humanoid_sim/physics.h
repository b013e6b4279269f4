// ODE physics of the simulator: a world with a ground plane and static geometry, and robots
// built from a RobotModel (ROS-free).
#pragma once

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "ode_humanoid_sim/robot_model.h"

namespace ode_humanoid_sim {

struct PhysicsOptions {
  double step = 0.001;          // s, fixed physics step
  // ODE quick-step iterations: with 50 the legs' joints came apart by 5-11 mm under a walk's
  // loads, so the soles through the joints' forward kinematics (what the walking controller
  // and odometry measure) were that far from the bodies; with 100, about 3 mm.
  int solver_iterations = 100;
  double erp = 0.2;             // joint error reduction
  double cfm = 1e-6;            // joint constraint force mixing
  double friction = 1.0;        // Coulomb coefficient, robot against anything
  double contact_erp = 0.2;
  double contact_cfm = 1e-5;
  int max_contacts = 8;         // per colliding pair of geoms
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  // m/s^2
  // Seed of ODE's solver, which reorders constraints at random. ODE keeps one generator for
  // the process: runs are repeatable when one world steps at a time.
  unsigned long solver_seed = 1;
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const PhysicsOptions& options = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Static (unmovable) geometry of the world; the ground plane z = 0 is always there.
  void addStaticBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size);

  // Bodies whose contacts are not simulated (touching neighbours of one robot).
  void excludePair(dBodyID a, dBodyID b);

  // One fixed step: collisions, then the solver. Callers drive the servos before.
  void step();

  double time() const { return time_; }
  const PhysicsOptions& options() const { return options_; }
  dWorldID world() const { return world_; }
  dSpaceID robotSpace() const { return robot_space_; }

  // Sum of the contact forces on a body during the last step (N, world frame).
  Eigen::Vector3d contactForce(dBodyID body) const;

 private:
  static void nearCallback(void* data, dGeomID a, dGeomID b);
  void collide(dGeomID a, dGeomID b);

  PhysicsOptions options_;
  dWorldID world_;
  dSpaceID robot_space_;   // everything that moves
  dSpaceID static_space_;  // ground and buildings
  dJointGroupID contacts_;
  std::set<std::pair<dBodyID, dBodyID>> excluded_;
  struct Contact {
    dBodyID first, second;  // either may be null (static geometry)
    dJointFeedback feedback;
  };
  std::vector<std::unique_ptr<Contact>> feedback_;  // stable addresses for ODE
  double time_ = 0.0;
};

struct ServoOptions {
  double gain = 60.0;  // 1/s: commanded joint velocity per unit of position error
};

// A URDF robot in ODE. Links joined by fixed joints are lumped into one rigid body; every
// other joint becomes an ODE joint with limits and a velocity servo whose force is bounded
// by the URDF effort.
class OdeRobot {
 public:
  // Places the root link at root_pose with joint positions q0 (zero if empty).
  OdeRobot(PhysicsWorld& world, const RobotModel& model, const Eigen::Isometry3d& root_pose,
           const std::vector<double>& q0 = {}, const ServoOptions& servo = {});
  ~OdeRobot();
  OdeRobot(const OdeRobot&) = delete;
  OdeRobot& operator=(const OdeRobot&) = delete;

  const RobotModel& model() const { return model_; }
  size_t bodyCount() const { return bodies_.size(); }
  size_t odeJointCount() const { return ode_joints_.size(); }
  double mass() const;  // kg, of the ODE bodies

  // Position targets by model joint index (fixed joints ignored), clamped to the limits.
  void setTargets(const std::vector<double>& q);
  const std::vector<double>& targets() const { return targets_; }
  // Sets the servo velocities and damping torques; call before every PhysicsWorld::step().
  void driveServos();

  // By model joint index. Continuous joints count whole turns, so read them at least every
  // half turn (driveServos() does, every step).
  std::vector<double> positions() const;
  std::vector<double> velocities() const;  // by model joint index
  std::vector<double> efforts() const;     // last servo torque/force by model joint index
  // The constraint force and torque (world axes; the torque about the body's COM) that the
  // actuated joint `joint` (model index) put on its child link's body in the last step.
  void jointWrenchOnChild(int joint, Eigen::Vector3d* force, Eigen::Vector3d* torque) const;

  Eigen::Isometry3d linkPose(int link) const;  // world pose of any link
  Eigen::Vector3d linkVelocity(int link) const;
  dBodyID bodyOf(int link) const { return bodies_[body_of_link_[link]]; }
  // Inertia tensor (about the COM, world axes) and COM of the body holding `link`.
  Eigen::Matrix3d bodyInertiaWorld(int link) const;
  Eigen::Vector3d bodyCom(int link) const;

  // Moves the whole robot rigidly (root at root_pose, joint positions q), at rest.
  void place(const Eigen::Isometry3d& root_pose, const std::vector<double>& q);

 private:
  PhysicsWorld& world_;
  const RobotModel model_;
  ServoOptions servo_;
  std::vector<dBodyID> bodies_;
  std::vector<int> body_of_link_;                  // link -> body index
  std::vector<Eigen::Isometry3d> link_in_body_;    // link frame in its body's frame (COM origin)
  std::vector<dJointID> ode_joints_;
  std::vector<int> ode_joint_of_;                  // model joint -> ode joint index, -1 if fixed
  std::vector<dGeomID> geoms_;
  std::vector<dTriMeshDataID> meshes_;
  std::vector<std::vector<float>> mesh_vertices_;
  std::vector<std::vector<dTriIndex>> mesh_indices_;
  std::vector<double> targets_;
  mutable std::vector<double> unwrapped_;  // continuous joints: angle with whole turns
  std::vector<dJointFeedback> servo_feedback_;
};

}  // namespace ode_humanoid_sim
