// The simulation loop without ROS: physics at a fixed step, camera frames on a sim-time
// schedule, lock-step with the frames' consumers, the robot's own odometry (leg kinematics
// and the IMU, state_estimation), ground truth.
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ode_humanoid_sim/imu.h"
#include "ode_humanoid_sim/joint_sensors.h"
#include "ode_humanoid_sim/physics.h"
#include "ode_humanoid_sim/robot_model.h"
#include "ode_humanoid_sim/walking_sensors.h"
#include "ode_humanoid_sim/world_model.h"
#include "state_estimation/state_estimator.h"

namespace ode_humanoid_sim {

// Lock-step: after a frame goes out, time stands still until every listed consumer has
// acknowledged that frame (or a later one). A consumer that has gone (its process died) is not
// waited for until it acknowledges a frame again: a respawned node rejoins with the first
// frame it has taken.
class LockStep {
 public:
  explicit LockStep(std::vector<std::string> consumers = {});
  void frameSent(int64_t stamp_ns);
  // false, and nothing changes, for a consumer not listed or a frame not sent yet (a forged or
  // garbled acknowledgement would otherwise let the simulation run on without that consumer).
  bool acknowledge(const std::string& consumer, int64_t stamp_ns);
  void gone(const std::string& consumer);
  bool present(const std::string& consumer) const;
  bool holding() const;
  std::vector<std::string> waitingFor() const;

 private:
  int indexOf(const std::string& consumer) const;  // -1: not a consumer

  std::vector<std::string> consumers_;
  std::vector<int64_t> acknowledged_;
  std::vector<bool> present_;
  int64_t frame_ = -1;
};

// The simulation's noise streams: each drawn from its own seed, made from the run's seed, so
// that one stream's draws do not shift another's (sim_node's ~seed; the benches as it does).
enum class NoiseStream { kImu, kJointSensors, kLight, kImageEffects, kStereoRig };
inline unsigned streamSeed(unsigned run_seed, NoiseStream stream) {
  switch (stream) {
    case NoiseStream::kImu: return run_seed * 2654435761u + 17u;
    case NoiseStream::kJointSensors: return run_seed * 2246822519u + 29u;
    case NoiseStream::kLight: return run_seed * 3266489917u + 41u;
    case NoiseStream::kStereoRig: return run_seed * 374761393u + 61u;
    case NoiseStream::kImageEffects: break;
  }
  return run_seed * 668265263u + 53u;
}

struct SimulatorOptions {
  PhysicsOptions physics;
  ServoOptions servo;
  // The robot's state estimate from its own sensors (state_estimation::StateEstimator): the
  // legs' forward kinematics of the encoders from the stance sole (which the foot force
  // sensors tell), the IMU's attitude filter for tilt and heading once calibrated (the first
  // estimator.attitude.standingTime() s, standing).
  state_estimation::StateEstimatorOptions estimator;
  double camera_rate = 10.0;  // Hz, sim time
  // Where the robot starts, standing in its zero posture (world frame, on the ground).
  double start_x = 0.0, start_y = 0.0, start_yaw = 0.0;  // m, m, rad
  std::vector<std::string> lock_step_consumers;         // empty: no lock-step
  // Lock-step overlapped: time goes on to the next frame while the consumers work on the last
  // one (their answers take effect there); else it stops at each frame until they acknowledge it.
  bool lock_step_overlap = false;
  // true (a debugging switch): odom, and the walking controller's base, are the ground truth
  // seen from where odometry started (no drift) instead of the robot's estimate.
  bool exact_odometry = false;
  // The IMU on `imu_link` (empty: none), its noise drawn from imu_seed.
  std::string imu_link = "torso";
  ImuOptions imu;
  unsigned imu_seed = 1;
  // The joint encoders and foot force-torque sensors, their noise drawn from joint_sensor_seed.
  JointSensorOptions joint_sensors;
  unsigned joint_sensor_seed = 1;
};

class Simulator {
 public:
  // `statics`: the world's collision boxes (WorldModel::staticBoxes()); the ground plane z = 0
  // is always there.
  Simulator(RobotModel model, std::vector<WorldBox> statics, SimulatorOptions options);

  // One physics step (servos, collisions, solver, sensors, odometry). Returns false, and does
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
  const SimulatorOptions& options() const { return options_; }
  const Eigen::Isometry3d& baseInOdom() const { return options_.exact_odometry ? exact_base_ : estimator_->baseInOdom(); }
  const state_estimation::StateEstimator& estimator() const { return *estimator_; }
  double soleForce(int side) const;  // vertical contact force on the left (0) / right (1) foot, N
  // The ground's true wrench on the left (0) / right (1) foot, as a 6-axis sensor in the ankle
  // would see it without noise (the sensor's reading: walkingSensors()).
  FootWrench footWrench(int side) const;
  // The base's true pose in odom as it stood when odometry started: what exact_odometry
  // publishes; for judging the estimate.
  Eigen::Isometry3d baseTruthInOdom() const { return world_to_odom_ * robot_->linkPose(model_.root()); }
  // What the walking controller senses now: the encoders' and force sensors' readings of the
  // last physics step (JointSensorModel) and the state estimate (baseInOdom()).
  WalkingSensors walkingSensors() const;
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
  void sense();  // the encoders and the foot sensors read the physics
  void updateOdometry();

  RobotModel model_;
  std::vector<WorldBox> statics_;
  SimulatorOptions options_;
  int64_t step_ns_;
  int64_t frame_ns_;
  int64_t step_count_ = 0;
  int64_t next_frame_ns_ = 0;
  int foot_link_[2];   // the soles
  int ankle_joint_[2];  // the actuated joint above each sole (model index)
  LockStep lock_step_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<OdeRobot> robot_;
  std::unique_ptr<state_estimation::StateEstimator> estimator_;
  Eigen::Isometry3d world_to_odom_ = Eigen::Isometry3d::Identity();  // at the start (exact_odometry)
  Eigen::Isometry3d exact_base_ = Eigen::Isometry3d::Identity();
  int imu_link_ = -1;
  std::unique_ptr<ImuModel> imu_;
  int64_t imu_ns_ = 0;                                    // sample period
  int64_t imu_stamp_ns_ = 0;                              // of the latest sample (or the start)
  Eigen::Vector3d imu_velocity_ = Eigen::Vector3d::Zero();  // of the link then, world frame
  Eigen::Matrix3d imu_orientation_ = Eigen::Matrix3d::Identity();  // of the link then
  ImuReading imu_reading_;
  uint64_t imu_samples_ = 0;
  std::vector<bool> prismatic_;  // per model joint: the encoder counts metres
  std::unique_ptr<JointSensorModel> joint_sensors_;
  WalkingSensors sensed_;  // the readings of the last physics step (base_in_odom unused)
};

}  // namespace ode_humanoid_sim
