#include "ode_humanoid_sim/sim_ros.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <nav_msgs/Odometry.h>
#include <ril_msgs/ExecutedStep.h>
#include <ril_msgs/WalkingStatus.h>
#include <ros/package.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "ode_humanoid_sim/msg_conversion.h"
#include "ril_common/ros/lock_step_consumer.h"
#include "ril_common/ros/msg_conversion.h"
#include "ril_common/ros/params.h"

namespace ode_humanoid_sim {

using ril_common::nonNegativeParam;
using ril_common::positiveParam;

namespace {

constexpr const char* kSides[2] = {"left", "right"};

// ~imu_link ("" for none), ~imu_rate and the noise figures (ImuOptions), each default its own;
// the IMU's noise is drawn from ~seed, apart from the odometry's and the solver's.
void readImuOptions(ros::NodeHandle& pnh, int seed, SimulatorOptions* options) {
  options->imu_link = pnh.param("imu_link", options->imu_link);
  ImuOptions& o = options->imu;
  o.rate = pnh.param("imu_rate", o.rate);
  o.gyro_noise_density = pnh.param("imu_gyro_noise_density", o.gyro_noise_density);
  o.gyro_bias_random_walk = pnh.param("imu_gyro_bias_random_walk", o.gyro_bias_random_walk);
  o.gyro_turn_on_bias = pnh.param("imu_gyro_turn_on_bias", o.gyro_turn_on_bias);
  o.accel_noise_density = pnh.param("imu_accel_noise_density", o.accel_noise_density);
  o.accel_bias_random_walk = pnh.param("imu_accel_bias_random_walk", o.accel_bias_random_walk);
  o.accel_turn_on_bias = pnh.param("imu_accel_turn_on_bias", o.accel_turn_on_bias);
  checkOptions(o);
  options->imu_seed = streamSeed(static_cast<unsigned>(seed), NoiseStream::kImu);
}

// ~encoder_counts, ~encoder_noise, ~foot_force_noise, ~foot_torque_noise (JointSensorOptions),
// each default its own; the noise drawn from ~seed in a stream of its own.
void readJointSensorOptions(ros::NodeHandle& pnh, int seed, SimulatorOptions* options) {
  JointSensorOptions& o = options->joint_sensors;
  o.encoder_counts = pnh.param("encoder_counts", o.encoder_counts);
  o.encoder_noise = pnh.param("encoder_noise", o.encoder_noise);
  o.force_noise = pnh.param("foot_force_noise", o.force_noise);
  o.torque_noise = pnh.param("foot_torque_noise", o.torque_noise);
  checkOptions(o);
  options->joint_sensor_seed = streamSeed(static_cast<unsigned>(seed), NoiseStream::kJointSensors);
}

// sim_node's cameras see as a small real camera would: a run's own light, an exposure and
// noise (the library's options default to none, the node's to these).
constexpr bool kVaryLight = true;
constexpr double kPixelNoise = 2.0, kExposureMin = 0.8, kExposureMax = 1.25;  // grey levels, gains

// ~vary_light and the light's ranges (LightOptions), ~pixel_noise, ~exposure_min/max
// (ImageEffectOptions): the cameras' run light and image effects, drawn from ~seed.
Scene runScene(ros::NodeHandle& pnh, int seed, const Scene& world) {
  LightOptions o;
  o.enabled = pnh.param("vary_light", kVaryLight);
  o.sun_elevation_min = pnh.param("sun_elevation_min", o.sun_elevation_min);
  o.sun_elevation_max = pnh.param("sun_elevation_max", o.sun_elevation_max);
  o.sun_scale_min = pnh.param("sun_scale_min", o.sun_scale_min);
  o.sun_scale_max = pnh.param("sun_scale_max", o.sun_scale_max);
  o.ambient_scale_min = pnh.param("ambient_scale_min", o.ambient_scale_min);
  o.ambient_scale_max = pnh.param("ambient_scale_max", o.ambient_scale_max);
  const Scene s = withRunLight(world, o, streamSeed(static_cast<unsigned>(seed), NoiseStream::kLight));
  if (o.enabled)
    ROS_INFO("sim: the run's light: sun towards (%.2f, %.2f, %.2f), sun %.2f, ambient %.2f (linear, green)",
             s.sun_direction.x(), s.sun_direction.y(), s.sun_direction.z(), s.sun_color.y(), s.ambient.y());
  return s;
}

// ~stereo_rotation_error, ~stereo_baseline_error (StereoRigErrorOptions): the right camera's
// pose off its calibration, drawn from ~seed.
Eigen::Isometry3d rigError(ros::NodeHandle& pnh, int seed) {
  StereoRigErrorOptions o;
  o.rotation_sigma = pnh.param("stereo_rotation_error", o.rotation_sigma);
  o.baseline_sigma = pnh.param("stereo_baseline_error", o.baseline_sigma);
  const Eigen::Isometry3d e = stereoRigError(o, streamSeed(static_cast<unsigned>(seed), NoiseStream::kStereoRig));
  if (o.rotation_sigma > 0 || o.baseline_sigma > 0)
    ROS_INFO("sim: the right camera is off its calibration by %.2e rad and %.2e m along the baseline",
             Eigen::AngleAxisd(e.linear()).angle(), e.translation().x());
  return e;
}

ImageEffectOptions imageEffectOptions(ros::NodeHandle& pnh) {
  ImageEffectOptions o;
  o.pixel_noise = pnh.param("pixel_noise", kPixelNoise);
  o.exposure_min = pnh.param("exposure_min", kExposureMin);
  o.exposure_max = pnh.param("exposure_max", kExposureMax);
  checkOptions(o);
  return o;
}

}  // namespace

SimRos::SimRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
  std::string urdf;
  RobotModel model = nh.getParam("robot_description", urdf)
                         ? RobotModel::fromUrdfString(urdf, "parameter robot_description")
                         : RobotModel::fromUrdfFile(pnh.param<std::string>(
                               "urdf_file", ros::package::getPath("ode_humanoid_sim") + "/urdf/humanoid.urdf"));
  SimulatorOptions options;
  options.physics.step = 1.0 / positiveParam(pnh, "physics_rate", 1000.0);
  options.camera_rate = positiveParam(pnh, "camera_rate", 10.0);
  const int seed = pnh.param("seed", 1);
  options.physics.solver_seed = static_cast<unsigned long>(seed);
  options.exact_odometry = pnh.param("exact_odometry", false);
  readImuOptions(pnh, seed, &options);
  readJointSensorOptions(pnh, seed, &options);
  options.start_x = pnh.param("start_x", 0.0);
  options.start_y = pnh.param("start_y", 0.0);
  options.start_yaw = pnh.param("start_yaw", 0.0);
  pnh.param<std::vector<std::string>>("lock_step_topics", options.lock_step_consumers, {});
  real_time_factor_ = nonNegativeParam(pnh, "real_time_factor", 0.0);  // 0: as fast as possible
  state_period_ns_ = std::llround(1e9 / positiveParam(pnh, "state_rate", 100.0));
  clock_period_ns_ = std::llround(1e9 / positiveParam(pnh, "clock_rate", 100.0));
  paused_ = pnh.param("paused", false);
  options.lock_step_overlap = pnh.param("lock_step_overlap", false);
  startup_settle_ = nonNegativeParam(pnh, "startup_settle", startup_settle_);
  startup_timeout_ = nonNegativeParam(pnh, "startup_timeout", startup_timeout_);
  consumers_ready_ = options.lock_step_consumers.empty() || startup_settle_ == 0;

  for (int side = 0; side < 2; ++side) {
    optical_link_[side] = model.linkIndex(std::string("stereo_") + kSides[side] + "_optical_frame");
    if (optical_link_[side] < 0)
      throw std::runtime_error(std::string("the robot has no link stereo_") + kSides[side] + "_optical_frame");
  }
  const std::string world_file = pnh.param<std::string>("world_file", "");
  const WorldModel world = world_file.empty() ? WorldModel() : WorldModel::fromSdfFile(world_file);
  sim_ = std::make_unique<Simulator>(std::move(model), world.staticBoxes(), options);
  imu_frame_ = options.imu_link;
  const RobotModel& robot = sim_->model();
  targets_.assign(robot.joints().size(), 0.0);
  targeted_.assign(robot.joints().size(), false);
  leg_joint_.assign(robot.joints().size(), false);
  if (pnh.param("walking", true)) {
    const std::string limits = pnh.param<std::string>(
        "step_limits", ros::package::getPath("ode_humanoid_sim") + "/config/step_limits.yaml");
    WalkingOptions walking;
    walking.heading_gain = pnh.param("heading_gain", walking.heading_gain);
    walking_ = std::make_unique<WalkingController>(robot, ril_common::loadStepLimits(limits), walking);
    // The legs: every joint between the root and a sole.
    for (const char* sole : {"l_sole", "r_sole"}) {
      for (int link = robot.linkIndex(sole); link != robot.root();) {
        int j = 0;
        while (robot.joints()[j].child != link) ++j;
        leg_joint_[j] = robot.joints()[j].actuated();
        link = robot.joints()[j].parent;
      }
    }
  }

  if (pnh.param("cameras", true)) {
    const int width = static_cast<int>(positiveParam(pnh, "image_width", 320.0));
    const int height = static_cast<int>(positiveParam(pnh, "image_height", 240.0));
    camera_ = PinholeCamera::fromHorizontalFov(width, height, positiveParam(pnh, "horizontal_fov", 1.0472));
    renderer_ = std::make_unique<Renderer>(width, height);
    renderer_->setScene(runScene(pnh, seed, world.scene()));
    image_effects_ = std::make_unique<ImageEffects>(imageEffectOptions(pnh),
                                                    streamSeed(static_cast<unsigned>(seed), NoiseStream::kImageEffects));
    right_error_ = rigError(pnh, seed);
    const auto q0 = std::vector<double>(sim_->model().joints().size(), 0.0);
    const auto poses = sim_->model().forwardKinematics(q0);
    const double baseline = (poses[optical_link_[1]].translation() - poses[optical_link_[0]].translation()).norm();
    image_transport::ImageTransport it(nh);
    for (int side = 0; side < 2; ++side) {
      const std::string frame = std::string("stereo_") + kSides[side] + "_optical_frame";
      info_[side] = cameraInfoMsg(camera_, side == 1 ? baseline : 0.0, frame);
      image_[side] = imageMsg(camera_, frame);
      // image_transport drops (and so does not latch) a frame nobody subscribes to, so a
      // consumer that subscribes after it would never get the frame lock-step waits for: each
      // new subscriber is sent the last frame.
      camera_pub_[side] = it.advertiseCamera(
          std::string("stereo/") + kSides[side] + "/image_raw", 2,
          [this, side](const image_transport::SingleSubscriberPublisher& sub) {
            if (frames_published_) sub.publish(image_[side]);
          },
          {},
          [this, side](const ros::SingleSubscriberPublisher& sub) {
            if (frames_published_) sub.publish(info_[side]);
          },
          {}, ros::VoidPtr(), true);
    }
  }
  clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 100);
  // Latched: robot_state_publisher starting while lock-step holds still gets the joints.
  joints_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 100, true);
  // Latched, as walking_status: a lock-step consumer waits for the robot's state at each frame's
  // stamp, and one whose subscription connects after the first frame's was sent (a loaded
  // start-up) would wait for it for ever, holding the simulation.
  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 100, true);
  // Latched too: a judge that comes while lock-step holds (a refused route) still learns where
  // the robot stands.
  truth_pub_ = nh.advertise<geometry_msgs::PoseStamped>("ground_truth/pose", 100, true);
  for (int side = 0; side < 2; ++side)
    contact_pub_[side] = nh.advertise<geometry_msgs::WrenchStamped>(
        std::string(side ? "r" : "l") + "_foot_contact", 10);
  if (sim_->hasImu()) imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu", 50);
  targets_sub_ = nh.subscribe("joint_targets", 10, &SimRos::onJointTargets, this);
  if (walking_) {
    walking_pub_ = nh.advertise<ril_msgs::WalkingStatus>("walking_status", 100, true);
    executed_pub_ = nh.advertise<ril_msgs::ExecutedStep>("executed_steps", 100);
    plan_sub_ = nh.subscribe("footstep_plan", 10, &SimRos::onFootstepPlan, this);
    services_.push_back(pnh.advertiseService("execute_plan", &SimRos::onExecutePlan, this));
    services_.push_back(pnh.advertiseService("stop_walking", &SimRos::onStopWalking, this));
  }
  ack_topics_ = options.lock_step_consumers;
  ack_connected_.assign(ack_topics_.size(), false);
  ack_watch_.resize(ack_topics_.size());
  for (const std::string& topic : options.lock_step_consumers)
    ack_subs_.push_back(nh.subscribe<ril_msgs::FrameAck>(
        topic, 10, [this, topic](const ril_msgs::FrameAck::ConstPtr& m) { onAck(topic, m); }));
  services_.push_back(pnh.advertiseService("reset", &SimRos::onReset, this));
  services_.push_back(pnh.advertiseService("pause", &SimRos::onPause, this));
  services_.push_back(pnh.advertiseService("step", &SimRos::onStep, this));
  services_.push_back(pnh.advertiseService("place_robot", &SimRos::onPlace, this));
}

ros::Time SimRos::now() const {
  ros::Time t;
  t.fromNSec(static_cast<uint64_t>(sim_->timeNs()));
  return t;
}

void SimRos::run() {
  publishClock();
  const ros::WallTime wall_start = ros::WallTime::now();
  const int64_t sim_start = sim_->timeNs();
  while (ros::ok()) {
    // Stepping ahead of the consumers, nothing is taken in before the next frame's stamp.
    if (!deferring_ || sim_->frameDue()) ros::spinOnce();
    if (paused_ || !advance()) {
      if (paused_) {
        held_since_ = ros::WallTime();  // a pause is not a hold
      } else {
        releaseGoneConsumers();
        warnIfHeld();
      }
      ros::WallDuration(0.0005).sleep();  // held by pause or lock-step: let callbacks come
      continue;
    }
    held_since_ = ros::WallTime();
    if (real_time_factor_ > 0) {
      const double ahead = (sim_->timeNs() - sim_start) * 1e-9 / real_time_factor_ -
                           (ros::WallTime::now() - wall_start).toSec();
      if (ahead > 0) ros::WallDuration(ahead).sleep();
    }
  }
}

// A consumer that never acknowledges a frame stops the simulation: say which, every
// kHeldWarning s of wall time it holds.
void SimRos::warnIfHeld() {
  constexpr double kHeldWarning = 10.0;  // s, wall time
  const ros::WallTime now = ros::WallTime::now();
  if (held_since_.isZero()) held_since_ = last_held_warning_ = now;
  if ((now - last_held_warning_).toSec() < kHeldWarning) return;
  last_held_warning_ = now;
  std::string waiting;
  for (const std::string& c : sim_->lockStep().waitingFor()) waiting += (waiting.empty() ? "" : ", ") + c;
  // Nobody to wait for: advance() holds before the first frame.
  if (waiting.empty()) waiting = "the lock-step consumers and robot_state_publisher to come up";
  ROS_WARN("lock-step: sim time %.3f s held for %.0f s of wall time, waiting for %s", sim_->timeNs() * 1e-9,
           (now - held_since_).toSec(), waiting.c_str());
}

// A consumer that has died: time goes on without it (a held simulation would stop every other
// node too) until it acknowledges a frame again, respawned. It has died when its
// acknowledgements had a publisher and lost it (the master replaced it with its respawn), or,
// held for it a second, when nothing that publishes them answers (PublisherWatch: roscpp keeps
// the link of a killed node). One that has not come up yet is waited for: it gets the held
// frame.
void SimRos::releaseGoneConsumers() {
  const bool held_long = !held_since_.isZero() && (ros::WallTime::now() - held_since_).toSec() >= 1.0;
  const std::vector<std::string> waiting = sim_->lockStep().waitingFor();
  for (size_t i = 0; i < ack_subs_.size(); ++i) {
    const bool connected = ack_subs_[i].getNumPublishers() > 0;
    const bool was_connected = ack_connected_[i];
    ack_connected_[i] = connected;
    if (!was_connected || !sim_->lockStep().present(ack_topics_[i])) continue;
    const bool held_by_it = std::find(waiting.begin(), waiting.end(), ack_topics_[i]) != waiting.end();
    if (connected && !ack_watch_[i].gone(ack_subs_[i].getTopic(), held_long && held_by_it)) continue;
    ack_connected_[i] = false;
    sim_->lockStep().gone(ack_topics_[i]);
    ROS_WARN("lock-step: %s: its node has gone; not waiting for it until it acknowledges a frame again",
             ack_topics_[i].c_str());
  }
}

// In lock-step the first frame waits until every consumer is up (its acknowledgements have a
// publisher) and robot_state_publisher takes the joints, and then ~startup_settle of wall time
// for the consumers' tf subscriptions to connect: one that missed the first frame's transforms
// would skip the frame, and the run would depend on how start-up went. A consumer not up after
// ~startup_timeout (a misconfigured node that dies at start, respawned again and again) is not
// waited for, as one that has gone: the others' run goes on, and its failure shows there.
bool SimRos::consumersReady() {
  if (consumers_ready_) return true;
  const ros::WallTime now = ros::WallTime::now();
  if (startup_began_.isZero()) startup_began_ = now;
  const bool up = joints_pub_.getNumSubscribers() > 0 &&
                  std::all_of(ack_subs_.begin(), ack_subs_.end(), [](const ros::Subscriber& s) { return s.getNumPublishers() > 0; });
  if (!up && startup_timeout_ > 0 && (now - startup_began_).toSec() >= startup_timeout_) {
    std::string missing = joints_pub_.getNumSubscribers() > 0 ? "" : "robot_state_publisher (joint_states)";
    for (size_t i = 0; i < ack_subs_.size(); ++i) {
      if (ack_subs_[i].getNumPublishers() > 0) continue;
      sim_->lockStep().gone(ack_topics_[i]);
      missing += (missing.empty() ? "" : ", ") + ack_topics_[i];
    }
    ROS_ERROR("lock-step: not up after ~startup_timeout (%.0f s of wall time): %s; the simulation starts without them",
              startup_timeout_, missing.c_str());
    consumers_ready_ = true;
    return true;
  }
  if (!up) {
    consumers_up_since_ = ros::WallTime();
    return false;
  }
  if (consumers_up_since_.isZero()) consumers_up_since_ = ros::WallTime::now();
  consumers_ready_ = (ros::WallTime::now() - consumers_up_since_).toSec() >= startup_settle_;
  return consumers_ready_;
}

bool SimRos::advance() {
  if (!consumersReady()) return false;
  if (sim_->frameDue()) {
    if (sim_->lockStep().holding()) return false;  // (overlapped) the consumers are at the last frame still
    deferring_ = false;
    flushOutbox();  // what happened since that frame, now that they are done with it
    // The robot's state at the frame's very stamp first: a consumer looks the camera up in tf
    // at that stamp and acts on the walking status of that stamp, and in lock-step no later
    // state comes until it has acknowledged.
    if (walking_) publishWalking();
    publishState();
    publishFrame();
    sim_->frameTaken();
    deferring_ = sim_->options().lock_step_overlap && sim_->lockStep().holding();
  }
  if (sim_->lockStep().holding() && !sim_->options().lock_step_overlap) return false;
  std::vector<double> targets = sim_->robot().targets();
  if (walking_) walking_->update(sim_->walkingSensors(), &targets);
  for (size_t j = 0; j < targets.size(); ++j)
    if (targeted_[j] && !leg_joint_[j]) targets[j] = targets_[j];  // head and arms: joint_targets
  sim_->setTargets(targets);
  sim_->step();
  // Every node takes each /clock message (each rospy node in Python): at every physics step
  // they cost more than the stack's perception. At every frame's stamp too: in lock-step the
  // consumers' time stands there.
  if (sim_->timeNs() >= next_clock_ns_ || sim_->frameDue()) {
    publishClock();
    next_clock_ns_ = sim_->timeNs() + clock_period_ns_;
  }
  if (walking_) publishExecutedSteps();
  if (sim_->imuSamples() != imu_published_) publishImu();
  if (sim_->timeNs() >= next_state_ns_) {
    if (walking_) publishWalking();
    publishState();
    next_state_ns_ = sim_->timeNs() + state_period_ns_;
  }
  return true;
}

void SimRos::flushOutbox() {
  for (const std::function<void()>& publish : outbox_) publish();
  outbox_.clear();
}

void SimRos::publishClock() {
  rosgraph_msgs::Clock clock;
  clock.clock = now();
  send([this, clock] { clock_pub_.publish(clock); });
}

void SimRos::publishState() {
  const ros::Time stamp = now();
  const RobotModel& model = sim_->model();
  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  // The encoders' readings; velocities by differencing them, as a servo driver does (a second
  // message at the same stamp, a frame's, repeats the velocities; the first after a start or
  // reset has none).
  const std::vector<double> q = sim_->walkingSensors().q, effort = sim_->robot().efforts();
  const int64_t t_ns = sim_->timeNs();
  if (published_q_ns_ < 0 || t_ns < published_q_ns_) published_v_.assign(q.size(), 0.0);
  if (published_q_ns_ >= 0 && t_ns > published_q_ns_)
    for (size_t j = 0; j < q.size(); ++j) published_v_[j] = (q[j] - published_q_[j]) / ((t_ns - published_q_ns_) * 1e-9);
  for (size_t j = 0; j < model.joints().size(); ++j) {
    if (!model.joints()[j].actuated()) continue;
    joints.name.push_back(model.joints()[j].name);
    joints.position.push_back(q[j]);
    joints.velocity.push_back(published_v_[j]);
    joints.effort.push_back(effort[j]);
  }
  published_q_ = q;
  published_q_ns_ = t_ns;
  send([this, joints] { joints_pub_.publish(joints); });

  const std::string base = model.links()[model.root()].name;
  const Eigen::Isometry3d truth = sim_->linkInWorld(model.root());
  const Eigen::Isometry3d odom = sim_->baseInOdom();
  const std::vector<geometry_msgs::TransformStamped> transforms{transformMsg(truth * odom.inverse(), "world", "odom", stamp),
                                                               transformMsg(odom, "odom", base, stamp)};
  send([this, transforms] { tf_.sendTransform(transforms); });
  nav_msgs::Odometry odom_msg;
  odom_msg.header.stamp = stamp;
  odom_msg.header.frame_id = "odom";
  odom_msg.child_frame_id = base;
  odom_msg.pose.pose = poseMsg(odom);
  send([this, odom_msg] { odom_pub_.publish(odom_msg); });
  geometry_msgs::PoseStamped truth_msg;
  truth_msg.header.stamp = stamp;
  truth_msg.header.frame_id = "world";
  truth_msg.pose = poseMsg(truth);
  send([this, truth_msg] { truth_pub_.publish(truth_msg); });
  for (int side = 0; side < 2; ++side) {
    geometry_msgs::WrenchStamped contact;
    contact.header.stamp = stamp;
    contact.header.frame_id = "world";
    contact.wrench.force.z = sim_->soleForce(side);
    send([this, side, contact] { contact_pub_[side].publish(contact); });
  }
}

void SimRos::publishFrame() {
  if (!renderer_) return;
  const ros::Time stamp = now();
  ++frame_seq_;
  for (int side = 0; side < 2; ++side) {
    const Eigen::Isometry3d optical = sim_->linkInWorld(optical_link_[side]) * (side == 1 ? right_error_ : Eigen::Isometry3d::Identity());
    renderer_->render(optical, camera_, image_[side].data.data());
    image_effects_->apply(image_[side].data.data(), image_[side].data.size());
    image_[side].header.stamp = info_[side].header.stamp = stamp;
    image_[side].header.seq = info_[side].header.seq = frame_seq_;
    camera_pub_[side].publish(image_[side], info_[side]);
  }
  frames_published_ = true;
}

void SimRos::onJointTargets(const sensor_msgs::JointState::ConstPtr& msg) {
  if (msg->name.size() != msg->position.size()) {
    ROS_WARN_THROTTLE(1.0, "joint_targets: %zu names but %zu positions; message ignored",
                      msg->name.size(), msg->position.size());
    return;
  }
  for (size_t i = 0; i < msg->name.size(); ++i) {
    const int j = sim_->model().jointIndex(msg->name[i]);
    if (j < 0 || !sim_->model().joints()[j].actuated()) {
      ROS_WARN_THROTTLE(1.0, "joint_targets: '%s' is not a moving joint of the robot; skipped",
                        msg->name[i].c_str());
      continue;
    }
    if (walking_ && leg_joint_[j]) {
      ROS_WARN_THROTTLE(1.0, "joint_targets: '%s' is driven by the walking controller; skipped",
                        msg->name[i].c_str());
      continue;
    }
    targets_[j] = msg->position[i];
    targeted_[j] = true;
  }
  if (!walking_) {  // without the controller the targets are the servos' own
    std::vector<double> targets = sim_->robot().targets();
    for (size_t j = 0; j < targets.size(); ++j)
      if (targeted_[j]) targets[j] = targets_[j];
    sim_->setTargets(targets);
  }
}

void SimRos::publishImu() {
  const ImuModel& imu = *sim_->imu();
  ros::Time stamp;
  stamp.fromNSec(static_cast<uint64_t>(sim_->imuStampNs()));
  const sensor_msgs::Imu msg = imuMsg(sim_->imuReading(), imu.gyroSampleSigma(), imu.accelSampleSigma(), imu_frame_, stamp);
  send([this, msg] { imu_pub_.publish(msg); });
  imu_published_ = sim_->imuSamples();
}

void SimRos::publishExecutedSteps() {
  const std::vector<ExecutedStep>& executed = walking_->executedSteps();
  if (executed.size() < executed_published_) executed_published_ = 0;  // a new plan began
  for (; executed_published_ < executed.size(); ++executed_published_) {
    const ExecutedStep& e = executed[executed_published_];
    ril_msgs::ExecutedStep msg;
    msg.index = e.index;
    msg.commanded = ril_common::footstepToMsg(e.commanded);
    msg.x = e.measured.x;
    msg.y = e.measured.y;
    msg.yaw = e.measured.yaw;
    msg.touchdown.fromSec(e.touchdown_time);
    send([this, msg] { executed_pub_.publish(msg); });
  }
}

void SimRos::publishWalking() {
  ril_msgs::WalkingStatus msg;
  msg.header.stamp = now();
  msg.header.frame_id = "odom";
  msg.state = static_cast<uint8_t>(walking_->state());
  msg.ready = walking_->ready();
  msg.fall_reason = walking_->fallReason();
  msg.support = static_cast<uint8_t>(walking_->supportPhase());
  msg.current_step = walking_->currentStep();
  msg.next_step = walking_->nextStepIndex();
  msg.executed_steps = static_cast<uint32_t>(walking_->executedSteps().size());
  msg.planned_zmp_x = walking_->plannedZmp().x();
  msg.planned_zmp_y = walking_->plannedZmp().y();
  msg.measured_zmp_x = walking_->measuredZmp().x();
  msg.measured_zmp_y = walking_->measuredZmp().y();
  msg.planned_com_x = walking_->plannedCom().x();
  msg.planned_com_y = walking_->plannedCom().y();
  msg.last_plan_result = last_plan_result_;
  msg.left_sole = ril_common::pose2DToMsg(walking_->footReference(ril_common::Foot::kLeft));
  msg.right_sole = ril_common::pose2DToMsg(walking_->footReference(ril_common::Foot::kRight));
  send([this, msg] { walking_pub_.publish(msg); });
}

PlanStatus SimRos::takePlan(const ril_msgs::FootstepPlan& msg) {
  std::vector<ril_common::Footstep> steps;
  for (const ril_msgs::Footstep& f : msg.steps) steps.push_back(ril_common::footstepFromMsg(f));
  PlanStatus status;
  if (std::any_of(msg.steps.begin(), msg.steps.end(),
                  [](const ril_msgs::Footstep& f) { return f.foot > ril_msgs::Footstep::RIGHT; })) {
    status.message = "field 'foot' must be LEFT (0) or RIGHT (1)";
  } else if (msg.replace_from < 0) {
    status = walking_->setPlan(ril_common::FootstepPlan{steps});
  } else {
    status = walking_->replacePlan(msg.replace_from, steps);
  }
  last_plan_result_ = status.accepted ? "accepted " + std::to_string(steps.size()) + " steps" : status.message;
  if (!status.accepted && !status.ready) ROS_INFO_THROTTLE(5.0, "footstep plan not taken yet: %s", status.message.c_str());
  else if (!status.accepted) ROS_WARN_THROTTLE(1.0, "footstep plan refused: %s", status.message.c_str());
  return status;
}

void SimRos::onFootstepPlan(const ril_msgs::FootstepPlan::ConstPtr& msg) { takePlan(*msg); }

bool SimRos::onExecutePlan(ril_msgs::ExecutePlan::Request& req, ril_msgs::ExecutePlan::Response& res) {
  const PlanStatus status = takePlan(req.plan);
  res.accepted = status.accepted;
  res.step = status.step;
  res.limit = status.limit;
  res.message = status.message;
  res.ready = status.ready;
  return true;
}

bool SimRos::onStopWalking(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  walking_->requestStop();
  res.success = true;
  res.message = std::string("stopping from state ") + toString(walking_->state());
  return true;
}

void SimRos::onAck(const std::string& consumer, const ril_msgs::FrameAck::ConstPtr& msg) {
  const bool was_present = sim_->lockStep().present(consumer);
  if (!sim_->lockStep().acknowledge(consumer, static_cast<int64_t>(msg->stamp.toNSec()))) {
    ROS_WARN_THROTTLE(5.0, "lock-step: %s acknowledges a frame at %.3f s not sent yet (sim time %.3f s): ignored",
                      consumer.c_str(), msg->stamp.toSec(), sim_->timeNs() * 1e-9);
    return;
  }
  if (!was_present)
    ROS_INFO("lock-step: %s acknowledges frames again (sim time %.3f s): waiting for it again", consumer.c_str(),
             msg->stamp.toSec());
}

bool SimRos::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  outbox_.clear();  // the time before the reset
  deferring_ = false;
  sim_->reset();
  if (image_effects_) image_effects_->restart();
  if (walking_) walking_->reset();
  executed_published_ = 0;
  imu_published_ = 0;
  next_state_ns_ = next_clock_ns_ = 0;
  publishClock();
  return true;
}

bool SimRos::onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  paused_ = req.data;
  res.success = true;
  res.message = paused_ ? "paused" : "running";
  return true;
}

bool SimRos::onStep(ril_msgs::StepSimulation::Request& req, ril_msgs::StepSimulation::Response& res) {
  for (uint32_t i = 0; i < req.steps && advance(); ++i) {
  }
  res.time = now();
  return true;
}

bool SimRos::onPlace(ril_msgs::PlaceRobot::Request& req, ril_msgs::PlaceRobot::Response& res) {
  if (!std::isfinite(req.x) || !std::isfinite(req.y) || !std::isfinite(req.yaw)) {
    res.success = false;
    res.message = "x, y and yaw must be finite numbers";
    return true;
  }
  sim_->place(req.x, req.y, req.yaw);
  if (walking_) walking_->reset();
  executed_published_ = 0;
  res.success = true;
  res.message = "placed";
  return true;
}

}  // namespace ode_humanoid_sim
