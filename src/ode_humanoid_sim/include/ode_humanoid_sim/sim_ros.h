// The simulator's ROS interface: parameters, topics, tf and services around the ROS-free
// Simulator and Renderer (package README: every name, unit and default).
#pragma once

#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <ril_msgs/ExecutePlan.h>
#include <ril_msgs/FootstepPlan.h>
#include <ril_msgs/FrameAck.h>
#include <ril_msgs/PlaceRobot.h>
#include <ril_msgs/StepSimulation.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Empty.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ode_humanoid_sim/camera_effects.h"
#include "ode_humanoid_sim/renderer.h"
#include "ode_humanoid_sim/simulator.h"
#include "ode_humanoid_sim/walking_controller.h"
#include "ril_common/ros/lock_step_consumer.h"

namespace ode_humanoid_sim {

class SimRos {
 public:
  // Reads every parameter once; throws std::runtime_error (or ModelError) for a start-up
  // misconfiguration, which the node reports as FATAL.
  SimRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  // Steps, publishes and serves until ROS shuts down.
  void run();

 private:
  // Lock-step: whether the first frame may go out (see sim_ros.cpp).
  bool consumersReady();
  bool advance();  // one physics step if not held; publishes what is due
  void warnIfHeld();
  void releaseGoneConsumers();
  void publishClock();
  void publishState();
  void publishFrame();
  void publishWalking();
  void publishExecutedSteps();
  void publishImu();
  PlanStatus takePlan(const ril_msgs::FootstepPlan& msg);
  void onFootstepPlan(const ril_msgs::FootstepPlan::ConstPtr& msg);
  bool onExecutePlan(ril_msgs::ExecutePlan::Request& req, ril_msgs::ExecutePlan::Response& res);
  bool onStopWalking(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void onJointTargets(const sensor_msgs::JointState::ConstPtr& msg);
  void onAck(const std::string& consumer, const ril_msgs::FrameAck::ConstPtr& msg);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  bool onStep(ril_msgs::StepSimulation::Request& req, ril_msgs::StepSimulation::Response& res);
  bool onPlace(ril_msgs::PlaceRobot::Request& req, ril_msgs::PlaceRobot::Response& res);
  ros::Time now() const;

  ros::NodeHandle nh_;
  std::unique_ptr<Simulator> sim_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<ImageEffects> image_effects_;  // the cameras' exposure and noise, both cameras
  Eigen::Isometry3d right_error_ = Eigen::Isometry3d::Identity();  // the right camera off its calibration
  std::unique_ptr<WalkingController> walking_;  // null with ~walking false
  std::vector<bool> leg_joint_;                 // joints the walking controller drives
  std::vector<double> targets_;                 // joint_targets received, by joint index
  std::vector<bool> targeted_;                  //   and which of them were set
  std::string last_plan_result_;
  size_t executed_published_ = 0;
  PinholeCamera camera_;
  double real_time_factor_ = 0.0;  // 0: as fast as possible
  int64_t state_period_ns_ = 0;
  // The encoders' readings last published and when (ns): joint_states' velocities difference them.
  std::vector<double> published_q_, published_v_;  // the last joint_states' positions and velocities
  int64_t published_q_ns_ = -1;
  int64_t next_state_ns_ = 0;
  int64_t clock_period_ns_ = 0, next_clock_ns_ = 0;
  bool paused_ = false;
  // Overlapped lock-step (~lock_step_overlap, SimulatorOptions): the simulation steps on to the
  // next frame while the consumers work on this one, and sends nothing of it (and takes nothing
  // in) until they have acknowledged this frame: they see what they would see held, what they
  // answer takes effect at the next frame's stamp, and the physics and the perception share the
  // two cores.
  bool deferring_ = false;                    // stepping ahead: messages wait in outbox_
  std::vector<std::function<void()>> outbox_;  // in the order they were made
  template <class Send>
  void send(Send&& publish) {
    if (deferring_) outbox_.emplace_back(std::forward<Send>(publish));
    else publish();
  }
  void flushOutbox();
  int optical_link_[2];
  sensor_msgs::CameraInfo info_[2];
  sensor_msgs::Image image_[2];
  bool frames_published_ = false;  // image_ and info_ hold the last frame
  uint32_t frame_seq_ = 0;          // the frames' header.seq, from 1: consumers count what they skip
  double startup_settle_ = 0.0;     // s, wall: lock-step's first frame, after the consumers are up
  bool consumers_ready_ = false;
  ros::WallTime consumers_up_since_;
  double startup_timeout_ = 60.0;   // s, wall: lock-step's first frame goes without consumers not up by then; 0: waits
  ros::WallTime startup_began_;
  ros::WallTime held_since_, last_held_warning_;  // lock-step holding since (zero: not held)

  ros::Publisher clock_pub_, joints_pub_, odom_pub_, truth_pub_, contact_pub_[2];
  ros::Publisher walking_pub_, executed_pub_, imu_pub_;
  std::string imu_frame_;       // the IMU's link
  uint64_t imu_published_ = 0;  // IMU samples published
  image_transport::CameraPublisher camera_pub_[2];
  tf2_ros::TransformBroadcaster tf_;
  ros::Subscriber targets_sub_, plan_sub_;
  std::vector<ros::Subscriber> ack_subs_;  // one per lock-step consumer, in ~lock_step_topics' order
  std::vector<std::string> ack_topics_;
  std::vector<bool> ack_connected_;  // its acknowledgements had a publisher when last looked at
  std::vector<ril_common::PublisherWatch> ack_watch_;
  std::vector<ros::ServiceServer> services_;
};

}  // namespace ode_humanoid_sim
