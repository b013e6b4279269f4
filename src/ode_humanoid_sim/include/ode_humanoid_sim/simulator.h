// The simulation loop without ROS: physics at a fixed step, camera frames on a sim-time
// schedule, lock-step with the frames' consumers, kinematic odometry, ground truth.
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ode_humanoid_sim/imu.h"
#include "ode_humanoid_sim/odometry.h"
#include "ode_humanoid_sim/physics.h"
#include "ode_humanoid_sim/robot_model.h"
#include "ode_humanoid_sim/world_model.h"

namespace ode_humanoid_sim {

// Lock-step: after a frame goes out, time stands still until every listed consumer has
// acknowledged that frame (or a later one).
class LockStep {
 public:
  explicit LockStep(std::vector<std::string> consumers = {});
  void frameSent(int64_t stamp_ns);
  void acknowledge(const std::string& consumer, int64_t stamp_ns);
  bool holding() const;
  std::vector<std::string> waitingFor() const;

 private:
  std::vector<std::string> consumers_;
  std::vector<int64_t> acknowledged_;
  int64_t frame_ = -1;
};

struct SimulatorOptions {
  PhysicsOptions physics;
  ServoOptions servo;
  OdometryOptions odometry;
  double camera_rate = 10.0;  // Hz, sim time
  // Where the robot starts, standing in its zero posture (world frame, on the ground).
  double start_x = 0.0, start_y = 0.0, start_yaw = 0.0;  // m, m, rad
  std::vector<std::string> lock_step_consumers;         // empty: no lock-step
  // true: odom is the ground truth seen from where odometry started (no drift), instead of
  // the kinematic odometry. The walking controller measures the feet that way too, so with it
  // what the robot perceives (in odom) and where it steps agree exactly.
  bool exact_odometry = false;
  // The IMU on `imu_link` (empty: none), its noise drawn from imu_seed.
  std::string imu_link = "torso";
  ImuOptions imu;
  unsigned imu_seed = 1;
};

class Simulator {
 public:
  // `statics`: the world's collision boxes (WorldModel::staticBoxes()); the ground plane z = 0
  // is always there.
  Simulator(RobotModel model, std::vector<WorldBox> statics, SimulatorOptions options);

  // One physics step (servos, collisions, solver, odometry). Returns false, and does
  // nothing, while lock-step holds.
  bool step();
  int64_t timeNs() const { return step_count_ * step_ns_; }
  // A camera frame is due at the current time; frameTaken() marks it sent.
  bool frameDue() const { return timeNs() >= next_frame_ns_; }
  void frameTaken();
  LockStep& lockStep() { return lock_step_; }

  const RobotModel& model() const { return model_; }
  OdeRobot& robot() { return *robot_; }
  const OdeRobot& robot() const { return *robot_; }
  Eigen::Isometry3d linkInWorld(int link) const { return robot_->linkPose(link); }
  const Eigen::Isometry3d& baseInOdom() const { return options_.exact_odometry ? exact_base_ : odometry_->baseInOdom(); }
  double soleForce(int side) const;  // vertical contact force on the left (0) / right (1) foot, N
  // The IMU's latest sample (none before the first sample period: imuSamples() == 0), taken at
  // imuStampNs(); imuSamples() counts them since the start.
  bool hasImu() const { return imu_ != nullptr; }
  const ImuReading& imuReading() const { return imu_reading_; }
  int64_t imuStampNs() const { return imu_stamp_ns_; }
  uint64_t imuSamples() const { return imu_samples_; }
  const ImuModel* imu() const { return imu_.get(); }

  void setTargets(const std::vector<double>& q) { robot_->setTargets(q); }
  // Puts the robot, standing at rest, at (x, y, yaw) on the ground; odometry restarts.
  void place(double x, double y, double yaw);
  // Back to the start: time 0, start pose, fresh odometry (same seed).
  void reset();

 private:
  void build(double x, double y, double yaw);
  void sampleImu();

  RobotModel model_;
  std::vector<WorldBox> statics_;
  SimulatorOptions options_;
  int64_t step_ns_;
  int64_t frame_ns_;
  int64_t step_count_ = 0;
  int64_t next_frame_ns_ = 0;
  int foot_link_[2];
  LockStep lock_step_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<OdeRobot> robot_;
  std::unique_ptr<KinematicOdometry> odometry_;
  Eigen::Isometry3d world_to_odom_ = Eigen::Isometry3d::Identity();  // at the start (exact_odometry)
  Eigen::Isometry3d exact_base_ = Eigen::Isometry3d::Identity();
  int imu_link_ = -1;
  std::unique_ptr<ImuModel> imu_;
  int64_t imu_ns_ = 0;                                    // sample period
  int64_t imu_stamp_ns_ = 0;                              // of the latest sample (or the start)
  Eigen::Vector3d imu_velocity_ = Eigen::Vector3d::Zero();  // of the link then, world frame
  ImuReading imu_reading_;
  uint64_t imu_samples_ = 0;
};

}  // namespace ode_humanoid_sim
