// The anchoring node's ROS interface: parameters, the exactly synchronised stereo pair, tf,
// the route, percepts, anchors, a tf frame per anchor, lock-step acknowledgements and the
// side query, around the ROS-free Recognizer and AnchorManager (package README: every name,
// unit and default).
#pragma once

#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <ril_msgs/Anchors.h>
#include <ril_msgs/Percepts.h>
#include <ril_msgs/QueryLandmark.h>
#include <ril_msgs/SymbolicRoute.h>
#include <ril_msgs/TopologicalMap.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "landmark_anchoring/anchoring.h"
#include "landmark_anchoring/msg_conversion.h"
#include "landmark_anchoring/recognition.h"
#include "ril_common/ros/camera_consumer.h"
#include "ril_common/ros/lock_step_consumer.h"

namespace landmark_anchoring {

class AnchoringRos {
 public:
  // Reads every parameter once; throws std::runtime_error or ModelError for a start-up
  // misconfiguration, which the node reports as FATAL.
  AnchoringRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  using Policy = message_filters::sync_policies::ExactTime<sensor_msgs::Image, sensor_msgs::Image,
                                                           sensor_msgs::CameraInfo, sensor_msgs::CameraInfo>;
  using Sync = message_filters::Synchronizer<Policy>;

  void onFrame(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right,
               const sensor_msgs::CameraInfoConstPtr& left_info, const sensor_msgs::CameraInfoConstPtr& right_info);
  void onRoute(const ril_msgs::SymbolicRoute::ConstPtr& msg);
  void onMap(const ril_msgs::TopologicalMap::ConstPtr& msg);
  bool onQuery(ril_msgs::QueryLandmark::Request& req, ril_msgs::QueryLandmark::Response& res);
  void onTf(const tf2_msgs::TFMessage::ConstPtr& msg);
  // The latest of `stamps` at or before `stamp` (within 0.1 s), else `fallback`; `exact`: first
  // waits (wall time, up to ~tf_timeout) for `stamp` itself.
  ros::Time poseTime(const std::deque<ros::Time>& stamps, const ros::Time& stamp, const ros::Time& fallback,
                     bool exact);
  // odom-style lookup waiting up to ~tf_timeout (warns on failure), or `timeout` s (quietly).
  bool lookup(const std::string& parent, const std::string& child, const ros::Time& stamp, Eigen::Isometry3d* pose,
              double timeout = -1);

  std::string odom_frame_, base_frame_, frame_prefix_;
  double tf_timeout_ = 0.5;  // s, wall time
  bool reproducible_ = false;
  bool publish_tf_ = true;
  ModelLibrary models_;
  std::unique_ptr<Recognizer> recognizer_;
  AnchorManager anchors_;
  ril_msgs::SymbolicRoute::ConstPtr route_;
  ril_msgs::TopologicalMap::ConstPtr map_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  message_filters::Subscriber<sensor_msgs::Image> left_sub_, right_sub_;
  message_filters::Subscriber<sensor_msgs::CameraInfo> left_info_sub_, right_info_sub_;
  std::unique_ptr<Sync> sync_;
  ros::Subscriber route_sub_, map_sub_, tf_sub_;
  // Stamps of the odom -> base and of the robot's other (joint) transforms received,
  // increasing; kept by their own thread (tf_queue_, tf_spinner_) so that a frame can wait for them.
  std::mutex stamps_mutex_;
  std::deque<ros::Time> base_stamps_, joint_stamps_;
  ros::CallbackQueue tf_queue_;
  std::unique_ptr<ros::AsyncSpinner> tf_spinner_;
  ros::Publisher percepts_pub_, anchors_pub_;
  ril_common::FrameAcknowledger ack_;
  std::unique_ptr<ril_common::FrameIntake> intake_;  // frames skipped, tf across the clock going back
  ros::ServiceServer query_srv_;
};

}  // namespace landmark_anchoring
