#include "ode_humanoid_sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ode_humanoid_sim {

namespace {

// The actuated joint nearest above `link` (through fixed joints), -1 if none.
int actuatedJointAbove(const RobotModel& model, int link) {
  for (int l = link; l >= 0;) {
    const auto& joints = model.joints();
    const auto j = std::find_if(joints.begin(), joints.end(), [&](const JointModel& m) { return m.child == l; });
    if (j == joints.end()) return -1;
    if (j->actuated()) return static_cast<int>(j - joints.begin());
    l = j->parent;
  }
  return -1;
}

}  // namespace

LockStep::LockStep(std::vector<std::string> consumers)
    : consumers_(std::move(consumers)), acknowledged_(consumers_.size(), -1), present_(consumers_.size(), true) {}

void LockStep::frameSent(int64_t stamp_ns) { frame_ = stamp_ns; }

int LockStep::indexOf(const std::string& consumer) const {
  const auto it = std::find(consumers_.begin(), consumers_.end(), consumer);
  return it == consumers_.end() ? -1 : static_cast<int>(it - consumers_.begin());
}

bool LockStep::acknowledge(const std::string& consumer, int64_t stamp_ns) {
  const int i = indexOf(consumer);
  if (i < 0 || stamp_ns > frame_) return false;
  acknowledged_[i] = std::max(acknowledged_[i], stamp_ns);
  present_[i] = true;
  return true;
}

void LockStep::gone(const std::string& consumer) {
  const int i = indexOf(consumer);
  if (i >= 0) present_[i] = false;
}

bool LockStep::present(const std::string& consumer) const {
  const int i = indexOf(consumer);
  return i >= 0 && present_[i];
}

bool LockStep::holding() const { return !waitingFor().empty(); }

std::vector<std::string> LockStep::waitingFor() const {
  std::vector<std::string> out;
  for (size_t i = 0; i < consumers_.size(); ++i)
    if (present_[i] && frame_ >= 0 && acknowledged_[i] < frame_) out.push_back(consumers_[i]);
  return out;
}

Simulator::Simulator(RobotModel model, std::vector<WorldBox> statics, SimulatorOptions options)
    : model_(std::move(model)),
      statics_(std::move(statics)),
      options_(std::move(options)),
      step_ns_(std::llround(options_.physics.step * 1e9)),
      frame_ns_(std::llround(1e9 / options_.camera_rate)),
      lock_step_(options_.lock_step_consumers) {
  if (step_ns_ <= 0 || options_.camera_rate <= 0)
    throw ModelError("simulator", "the physics step and the camera rate must be > 0");
  if (!options_.imu_link.empty()) {
    imu_link_ = model_.linkIndex(options_.imu_link);
    if (imu_link_ < 0) throw ModelError(model_.name(), "the robot has no link '" + options_.imu_link + "' for the IMU");
    imu_ = std::make_unique<ImuModel>(options_.imu, options_.imu_seed);
    imu_ns_ = std::llround(1e9 / options_.imu.rate);
  }
  foot_link_[0] = model_.linkIndex("l_sole");
  foot_link_[1] = model_.linkIndex("r_sole");
  if (foot_link_[0] < 0 || foot_link_[1] < 0)
    throw ModelError(model_.name(), "the robot needs the REP-120 frames l_sole and r_sole");
  for (int side = 0; side < 2; ++side) {
    ankle_joint_[side] = actuatedJointAbove(model_, foot_link_[side]);
    if (ankle_joint_[side] < 0)
      throw ModelError(model_.name(), "no actuated joint above " + model_.links()[foot_link_[side]].name);
  }
  for (const JointModel& j : model_.joints()) prismatic_.push_back(j.kind == JointKind::kPrismatic);
  joint_sensors_ = std::make_unique<JointSensorModel>(options_.joint_sensors, options_.joint_sensor_seed);
  build(options_.start_x, options_.start_y, options_.start_yaw);
}

void Simulator::build(double x, double y, double yaw) {
  robot_.reset();
  world_ = std::make_unique<PhysicsWorld>(options_.physics);
  for (const WorldBox& b : statics_) world_->addStaticBox(b.pose, b.size);
  const std::vector<double> q0(model_.joints().size(), 0.0);
  const auto poses = model_.forwardKinematics(q0);
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  root.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  root.translation() = Eigen::Vector3d(x, y, -poses[foot_link_[0]].translation().z());
  robot_ = std::make_unique<OdeRobot>(*world_, model_, root, q0, options_.servo);
  sense();
  estimator_ = std::make_unique<state_estimation::StateEstimator>(options_.estimator);
  updateOdometry();  // odom starts here, on the left sole standing flat
  world_to_odom_ = estimator_->baseInOdom() * robot_->linkPose(model_.root()).inverse();
  exact_base_ = estimator_->baseInOdom();
  imu_stamp_ns_ = timeNs();  // at rest: the next sample's acceleration from zero velocity
  imu_velocity_ = Eigen::Vector3d::Zero();
  if (imu_link_ >= 0) imu_orientation_ = robot_->linkPose(imu_link_).linear();
}

// The link's mean angular velocity and mean acceleration over the sample period (what an
// IMU's own low-pass filter and decimation give: the instantaneous rate of a walking torso,
// which the contacts shake at the physics rate, would alias), both in the link's frame, with
// gravity.
void Simulator::sampleImu() {
  const Eigen::Isometry3d pose = robot_->linkPose(imu_link_);
  const Eigen::Vector3d velocity = robot_->linkVelocity(imu_link_);
  const double dt = (timeNs() - imu_stamp_ns_) * 1e-9;
  const Eigen::Vector3d acceleration = (velocity - imu_velocity_) / dt;
  const Eigen::AngleAxisd turned(imu_orientation_.transpose() * pose.linear());  // in the link's frame
  const Eigen::Matrix3d to_link = pose.linear().transpose();
  imu_reading_ = imu_->measure(turned.axis() * (turned.angle() / dt), to_link * (acceleration - options_.physics.gravity));
  imu_orientation_ = pose.linear();
  imu_velocity_ = velocity;
  imu_stamp_ns_ = timeNs();
  ++imu_samples_;
}

bool Simulator::step() {
  // Held until the consumers have acknowledged the last frame; overlapped, at the next one only.
  if (lock_step_.holding() && (!options_.lock_step_overlap || frameDue())) return false;
  robot_->driveServos();
  world_->step();
  ++step_count_;
  sense();
  if (imu_ && timeNs() - imu_stamp_ns_ >= imu_ns_) {
    const double dt = (timeNs() - imu_stamp_ns_) * 1e-9;
    sampleImu();
    estimator_->addImu(imu_reading_.angular_velocity, imu_reading_.linear_acceleration, dt);
  }
  updateOdometry();
  if (options_.exact_odometry) exact_base_ = baseTruthInOdom();
  return true;
}

void Simulator::sense() {
  sensed_.t = timeNs() * 1e-9;
  sensed_.q = joint_sensors_->encoders(robot_->positions(), prismatic_);
  for (int side = 0; side < 2; ++side) sensed_.foot[side] = joint_sensors_->footSensor(footWrench(side));
}

// What the robot itself knows: its encoders through the legs' forward kinematics, its foot
// force sensors, and its IMU (taken to the base through the model).
void Simulator::updateOdometry() {
  const std::vector<Eigen::Isometry3d> poses = model_.forwardKinematics(sensed_.q);
  const Eigen::Isometry3d base_from_root = poses[model_.root()].inverse();
  const Eigen::Isometry3d sole_in_base[2] = {base_from_root * poses[foot_link_[0]], base_from_root * poses[foot_link_[1]]};
  // Before any step the joints have reported no wrench: nothing carries, the left sole stands.
  const double force[2] = {step_count_ > 0 ? sensed_.foot[0].force.z() : 0.0, step_count_ > 0 ? sensed_.foot[1].force.z() : 0.0};
  std::optional<Eigen::Isometry3d> imu_in_base;
  if (imu_) imu_in_base = base_from_root * poses[imu_link_];
  estimator_->addLegs(sole_in_base, force, imu_in_base);
}

void Simulator::frameTaken() {
  lock_step_.frameSent(timeNs());
  next_frame_ns_ = (timeNs() / frame_ns_ + 1) * frame_ns_;
}

double Simulator::soleForce(int side) const {
  return world_->contactForce(robot_->bodyOf(foot_link_[side])).z();
}

FootWrench Simulator::footWrench(int side) const {
  // The foot body in static balance between the ground, gravity and the ankle joint (whose
  // constraint wrench ODE reports); the centre of pressure is where the ground's wrench has no
  // moment about the horizontal axes on the sole's plane.
  const int sole_link = foot_link_[side];
  Eigen::Vector3d joint_force, joint_torque;
  robot_->jointWrenchOnChild(ankle_joint_[side], &joint_force, &joint_torque);
  dMass mass;
  dBodyGetMass(robot_->bodyOf(sole_link), &mass);
  const Eigen::Vector3d force = -joint_force - mass.mass * options_.physics.gravity;  // ground on foot
  const Eigen::Vector3d torque = -joint_torque;                                      // about the foot's COM
  const Eigen::Isometry3d sole = robot_->linkPose(sole_link);
  FootWrench w;
  w.force = sole.linear().transpose() * force;
  if (std::abs(force.z()) < 1e-9) return w;
  const Eigen::Vector3d c = robot_->bodyCom(sole_link);
  const double h = c.z() - sole.translation().z();
  const Eigen::Vector3d p(c.x() - (torque.y() + h * force.x()) / force.z(),
                          c.y() - (h * force.y() - torque.x()) / force.z(), sole.translation().z());
  w.cop = (sole.inverse() * p).head<2>();
  return w;
}

WalkingSensors Simulator::walkingSensors() const {
  WalkingSensors s = sensed_;
  s.base_in_odom = baseInOdom();
  s.base_ready = options_.exact_odometry || estimator_->ready();
  return s;
}

void Simulator::place(double x, double y, double yaw) { build(x, y, yaw); }

void Simulator::reset() {
  step_count_ = 0;
  next_frame_ns_ = 0;
  lock_step_ = LockStep(options_.lock_step_consumers);
  if (imu_) imu_ = std::make_unique<ImuModel>(options_.imu, options_.imu_seed);  // the same run again
  joint_sensors_ = std::make_unique<JointSensorModel>(options_.joint_sensors, options_.joint_sensor_seed);
  imu_samples_ = 0;
  build(options_.start_x, options_.start_y, options_.start_yaw);
}

}  // namespace ode_humanoid_sim
