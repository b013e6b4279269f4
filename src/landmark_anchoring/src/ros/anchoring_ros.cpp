#include "landmark_anchoring/anchoring_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <ros/package.h>

#include <boost/bind/bind.hpp>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "landmark_anchoring/lexicon_models.h"
#include "landmark_anchoring/msg_conversion.h"
#include "ril_common/ros/camera_consumer.h"
#include "ril_common/ros/msg_conversion.h"

namespace landmark_anchoring {

AnchoringRos::AnchoringRos(ros::NodeHandle nh, ros::NodeHandle pnh) : tf_listener_(tf_buffer_) {
  intake_ = std::make_unique<ril_common::FrameIntake>(nh, &tf_buffer_, "anchoring");
  const std::string share = ros::package::getPath("landmark_anchoring");
  const std::string lexicon =
      pnh.param<std::string>("lexicon", ros::package::getPath("ril_interpreter") + "/config/lexicon.yaml");
  const std::string models_dir = pnh.param<std::string>("models_dir", share + "/models");
  models_ = loadLexiconModels(lexicon, models_dir);
  odom_frame_ = pnh.param<std::string>("odom_frame", "odom");
  base_frame_ = pnh.param<std::string>("base_frame", "base_link");
  frame_prefix_ = pnh.param<std::string>("anchor_frame_prefix", "anchor_");
  tf_timeout_ = pnh.param("tf_timeout", 0.5);
  reproducible_ = pnh.param("reproducible", false);
  publish_tf_ = pnh.param("publish_tf", true);
  RecognizerOptions ro;
  ro.accept = pnh.param("accept", ro.accept);
  ro.candidate = pnh.param("candidate", ro.candidate);
  ro.sift_revisit = pnh.param("sift_revisit", ro.sift_revisit);
  recognizer_ = std::make_unique<Recognizer>(models_, ro);
  AnchoringOptions ao;
  ao.lost_after = pnh.param("lost_after", ao.lost_after);
  ao.gate = pnh.param("gate", ao.gate);
  ao.conflict_distance = pnh.param("conflict_distance", ao.conflict_distance);
  anchors_ = AnchorManager(ao);

  const int queue = pnh.param("queue_size", 100);
  left_sub_.subscribe(nh, "stereo/left/image_raw", queue);
  right_sub_.subscribe(nh, "stereo/right/image_raw", queue);
  left_info_sub_.subscribe(nh, "stereo/left/camera_info", queue);
  right_info_sub_.subscribe(nh, "stereo/right/camera_info", queue);
  sync_ = std::make_unique<Sync>(Policy(queue), left_sub_, right_sub_, left_info_sub_, right_info_sub_);
  sync_->registerCallback(&AnchoringRos::onFrame, this);
  route_sub_ = nh.subscribe(pnh.param<std::string>("route_topic", "ril/symbolic_route"), 1, &AnchoringRos::onRoute, this);
  map_sub_ = nh.subscribe(pnh.param<std::string>("map_topic", "ril/topological_map"), 1, &AnchoringRos::onMap, this);
  percepts_pub_ = pnh.advertise<ril_msgs::Percepts>("percepts", 10);
  anchors_pub_ = pnh.advertise<ril_msgs::Anchors>("anchors", 10, true);
  ack_ = ril_common::FrameAcknowledger(nh, pnh, "anchoring/frame_ack");
  query_srv_ = pnh.advertiseService("query_landmark", &AnchoringRos::onQuery, this);
  ros::SubscribeOptions so = ros::SubscribeOptions::create<tf2_msgs::TFMessage>(
      "/tf", 500, boost::bind(&AnchoringRos::onTf, this, boost::placeholders::_1), ros::VoidPtr(), &tf_queue_);
  tf_sub_ = nh.subscribe(so);
  tf_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &tf_queue_);
  tf_spinner_->start();
}

void AnchoringRos::onTf(const tf2_msgs::TFMessage::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(stamps_mutex_);
  auto record = [](std::deque<ros::Time>& q, const ros::Time& t) {
    if (!q.empty() && t < q.back()) q.clear();  // time went back (reset)
    if (q.empty() || t > q.back()) q.push_back(t);
    while (q.size() > 500) q.pop_front();
  };
  for (const geometry_msgs::TransformStamped& t : msg->transforms) {
    if (t.header.frame_id == odom_frame_ && t.child_frame_id == base_frame_) record(base_stamps_, t.header.stamp);
    else if (t.header.frame_id != odom_frame_ && t.child_frame_id.compare(0, frame_prefix_.size(), frame_prefix_) != 0 &&
             t.header.frame_id != "world")
      record(joint_stamps_, t.header.stamp);  // the robot's moving joints (robot_state_publisher)
  }
}

// The time to take the camera's pose at: the latest robot pose published at or before the
// frame (the simulator publishes its state between frames, and in lock-step nothing after
// the frame until it is acknowledged). With `exact` (~reproducible), the pose stamped at the
// frame itself, waited for: sim_node publishes its state at each frame's stamp just before the
// frame, and from a bag the frame may come first. The same choice live and from a bag: the
// same anchors.
ros::Time AnchoringRos::poseTime(const std::deque<ros::Time>& stamps, const ros::Time& stamp, const ros::Time& fallback,
                                 bool exact) {
  const auto latest = [&]() -> std::optional<ros::Time> {
    std::lock_guard<std::mutex> lock(stamps_mutex_);
    for (auto it = stamps.rbegin(); it != stamps.rend(); ++it)
      if (*it <= stamp) return *it;
    return std::nullopt;
  };
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(tf_timeout_);
  std::optional<ros::Time> t = latest();
  while (exact && (!t || *t != stamp) && ros::WallTime::now() <= until && ros::ok()) {
    ros::WallDuration(0.0005).sleep();
    t = latest();
  }
  return t && stamp - *t < ros::Duration(0.1) ? *t : fallback;
}

void AnchoringRos::onRoute(const ril_msgs::SymbolicRoute::ConstPtr& msg) {
  route_ = msg;
  anchors_.setRoute(routeFromMsgs(*route_, map_ && map_->header.stamp == route_->header.stamp ? map_.get() : nullptr));
}

void AnchoringRos::onMap(const ril_msgs::TopologicalMap::ConstPtr& msg) {
  map_ = msg;
  if (route_ && route_->header.stamp == map_->header.stamp) anchors_.setRoute(routeFromMsgs(*route_, map_.get()));
}

bool AnchoringRos::lookup(const std::string& parent, const std::string& child, const ros::Time& stamp,
                          Eigen::Isometry3d* pose, double timeout) {
  // Waits in wall time: in lock-step, sim time stands still until this frame is acknowledged.
  const bool quiet = timeout >= 0;  // a wait that may fail
  std::string error;
  if (!ril_common::waitForTransform(tf_buffer_, parent, child, stamp, quiet ? timeout : tf_timeout_, &error)) {
    if (quiet) return false;
    // (Throttled in wall time: sim time may stand still.)
    static ros::WallTime last;
    if ((ros::WallTime::now() - last).toSec() > 5.0) {
      last = ros::WallTime::now();
      ROS_WARN("anchoring: no transform %s -> %s at %.3f: %s", parent.c_str(), child.c_str(), stamp.toSec(), error.c_str());
    }
    return false;
  }
  *pose = ril_common::isometryFromMsg(tf_buffer_.lookupTransform(parent, child, stamp).transform);
  return true;
}

void AnchoringRos::onFrame(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right,
                           const sensor_msgs::CameraInfoConstPtr& left_info, const sensor_msgs::CameraInfoConstPtr& right_info) {
  const auto t0 = std::chrono::steady_clock::now();
  const ros::Time stamp = left->header.stamp;
  if (!intake_->take(left->header)) return;
  StereoFrame frame;
  try {
    const ril_common::StereoPair pair = ril_common::stereoPairOf(*left, *right, *left_info, *right_info);
    if (pair.left.channels() != 3 || pair.right.channels() != 3)
      throw std::invalid_argument("image encoding '" + left->encoding + "', '" + right->encoding +
                                  "' (expected rgb8 or bgr8: recognition needs colour)");
    frame.left = pair.left, frame.right = pair.right, frame.camera = pair.camera;
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "anchoring: %s; frame skipped", e.what());
    ack_.acknowledge(stamp);
    return;
  }
  frame.time = stamp.toSec();
  // The robot in odom at its latest pose published at or before the frame; the camera on the
  // robot at the latest joint frames published at or before that (robot_state_publisher
  // throttles them), else the latest there are (a robot without moving joints).
  // ~reproducible: the robot's pose at the frame's stamp and the joint frames at exactly that
  // time are waited for (robot_state_publisher publishing every joint state): the same poses
  // live and from a bag, whatever the order messages come in.
  const ros::Time pose_time = poseTime(base_stamps_, stamp, stamp, reproducible_);
  Eigen::Isometry3d base, camera_in_base;
  frame.has_pose = !pose_time.isZero() && lookup(odom_frame_, base_frame_, pose_time, &base);
  if (frame.has_pose) {
    const bool exact = reproducible_ && lookup(base_frame_, left->header.frame_id, pose_time, &camera_in_base, tf_timeout_);
    if (reproducible_ && !exact)
      ROS_WARN("anchoring: no joint frames at %.3f s within %.1f s of wall time; the camera from the latest ones (not "
               "reproducible)", pose_time.toSec(), tf_timeout_);
    frame.has_pose = exact || lookup(base_frame_, left->header.frame_id, poseTime(joint_stamps_, pose_time, ros::Time(0), false),
                                     &camera_in_base);
  }
  if (frame.has_pose) frame.left_in_odom = base * camera_in_base;
  const bool has_base = frame.has_pose;
  const std::vector<Percept> percepts = recognizer_->recognise(frame);
  if (frame.has_pose) anchors_.update(percepts, frame, has_base ? &base : nullptr);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  ril_msgs::Percepts pm;
  pm.header.stamp = stamp;
  pm.header.frame_id = frame.has_pose ? odom_frame_ : left->header.frame_id;
  for (const Percept& p : percepts)
    pm.percepts.push_back(toMsg(p, frame.has_pose ? anchors_.sideOf(anchors_.bearingOf(p.position)) : ""));
  pm.processing_ms = ms;
  percepts_pub_.publish(pm);
  {
    // Every frame, with or without a pose (then the anchors as they were): a consumer in
    // lock-step reads one Anchors message per frame.
    ril_msgs::Anchors am;
    am.header.stamp = stamp;
    am.header.frame_id = odom_frame_;
    std::vector<geometry_msgs::TransformStamped> frames;
    for (const Anchor& a : anchors_.anchors()) {
      am.anchors.push_back(toMsg(a, anchors_, frame_prefix_));
      frames.push_back(transformMsg(a.position, odom_frame_, frame_prefix_ + std::to_string(a.id), stamp));
    }
    for (const AnchorReport& r : anchors_.reports()) {
      am.report_kinds.push_back(toString(r.kind));
      am.reports.push_back(r.text);
      ROS_INFO("anchoring: %s", r.text.c_str());
    }
    anchors_pub_.publish(am);
    if (publish_tf_ && !frames.empty()) tf_broadcaster_.sendTransform(frames);
  }
  ack_.acknowledge(stamp);
}

bool AnchoringRos::onQuery(ril_msgs::QueryLandmark::Request& req, ril_msgs::QueryLandmark::Response& res) {
  std::string side = req.side;
  for (char& c : side) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (!side.empty() && side != "LEFT" && side != "RIGHT" && side != "AHEAD" && side != "FRONT" && side != "FORWARD") {
    res.visible = false;
    res.message = "side '" + req.side + "' is not LEFT, RIGHT, AHEAD or empty";
    return true;
  }
  const AnchorManager::Query q = anchors_.query(req.landmark, side == "FRONT" || side == "FORWARD" ? "AHEAD" : side);
  res.visible = q.visible;
  res.confidence = q.confidence;
  res.message = q.message;
  if (q.anchor) res.anchor = toMsg(*q.anchor, anchors_, frame_prefix_);
  return true;
}

}  // namespace landmark_anchoring
