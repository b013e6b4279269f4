#include "ode_humanoid_sim/simulator.h"

#include <algorithm>
#include <cmath>

namespace ode_humanoid_sim {

LockStep::LockStep(std::vector<std::string> consumers)
    : consumers_(std::move(consumers)), acknowledged_(consumers_.size(), -1) {}

void LockStep::frameSent(int64_t stamp_ns) { frame_ = stamp_ns; }

void LockStep::acknowledge(const std::string& consumer, int64_t stamp_ns) {
  for (size_t i = 0; i < consumers_.size(); ++i)
    if (consumers_[i] == consumer) acknowledged_[i] = std::max(acknowledged_[i], stamp_ns);
}

bool LockStep::holding() const { return !waitingFor().empty(); }

std::vector<std::string> LockStep::waitingFor() const {
  std::vector<std::string> out;
  for (size_t i = 0; i < consumers_.size(); ++i)
    if (frame_ >= 0 && acknowledged_[i] < frame_) out.push_back(consumers_[i]);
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
  odometry_ = std::make_unique<KinematicOdometry>(model_, q0, options_.odometry);
  world_to_odom_ = odometry_->baseInOdom() * robot_->linkPose(model_.root()).inverse();
  exact_base_ = odometry_->baseInOdom();
  imu_stamp_ns_ = timeNs();  // at rest: the next sample's acceleration from zero velocity
  imu_velocity_ = Eigen::Vector3d::Zero();
}

// The link's angular velocity now and its mean acceleration over the sample period (what an
// IMU's own low-pass filter and decimation give), both in the link's frame, with gravity.
void Simulator::sampleImu() {
  const Eigen::Isometry3d pose = robot_->linkPose(imu_link_);
  const Eigen::Vector3d velocity = robot_->linkVelocity(imu_link_);
  const double dt = (timeNs() - imu_stamp_ns_) * 1e-9;
  const Eigen::Vector3d acceleration = (velocity - imu_velocity_) / dt;
  const dReal* w = dBodyGetAngularVel(robot_->bodyOf(imu_link_));
  const Eigen::Matrix3d to_link = pose.linear().transpose();
  imu_reading_ = imu_->measure(to_link * Eigen::Vector3d(w[0], w[1], w[2]),
                               to_link * (acceleration - options_.physics.gravity));
  imu_velocity_ = velocity;
  imu_stamp_ns_ = timeNs();
  ++imu_samples_;
}

bool Simulator::step() {
  if (lock_step_.holding()) return false;
  robot_->driveServos();
  world_->step();
  ++step_count_;
  odometry_->update(robot_->positions(), soleForce(0), soleForce(1));
  if (options_.exact_odometry) exact_base_ = world_to_odom_ * robot_->linkPose(model_.root());
  if (imu_ && timeNs() - imu_stamp_ns_ >= imu_ns_) sampleImu();
  return true;
}

void Simulator::frameTaken() {
  lock_step_.frameSent(timeNs());
  next_frame_ns_ = (timeNs() / frame_ns_ + 1) * frame_ns_;
}

double Simulator::soleForce(int side) const {
  return world_->contactForce(robot_->bodyOf(foot_link_[side])).z();
}

void Simulator::place(double x, double y, double yaw) { build(x, y, yaw); }

void Simulator::reset() {
  step_count_ = 0;
  next_frame_ns_ = 0;
  lock_step_ = LockStep(options_.lock_step_consumers);
  if (imu_) imu_ = std::make_unique<ImuModel>(options_.imu, options_.imu_seed);  // the same run again
  imu_samples_ = 0;
  build(options_.start_x, options_.start_y, options_.start_yaw);
}

}  // namespace ode_humanoid_sim
