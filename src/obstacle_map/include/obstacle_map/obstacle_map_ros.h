// obstacle_map_node's ROS interface: the exactly synchronised stereo pair, the camera's pose
// in odom from tf at the frame's stamp, lock-step acknowledgements, the OctoMap and its 2-D
// projection published latched, the save service; around the ROS-free StereoPoints and
// ObstacleMap (package README, "obstacle_map_node": every name, unit and default).
#pragma once

#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ril_msgs/Octomap.h>
#include <ril_msgs/SaveOctomap.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>

#include "obstacle_map/ground_markings.h"
#include "obstacle_map/obstacle_map.h"
#include "obstacle_map/row_alignment.h"
#include "obstacle_map/stereo_points.h"
#include "obstacle_map/viewpoint_gate.h"
#include "ril_common/ros/camera_consumer.h"
#include "ril_common/ros/lock_step_consumer.h"

namespace obstacle_map {

class ObstacleMapRos {
 public:
  // Reads every parameter once; throws std::invalid_argument / InputError for a start-up
  // misconfiguration (the node reports it as FATAL).
  ObstacleMapRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  using Policy = message_filters::sync_policies::ExactTime<sensor_msgs::Image, sensor_msgs::Image,
                                                           sensor_msgs::CameraInfo, sensor_msgs::CameraInfo>;

  void onFrame(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right,
               const sensor_msgs::CameraInfoConstPtr& left_info, const sensor_msgs::CameraInfoConstPtr& right_info);
  // The camera's pose in odom at `stamp`: the robot's at the stamp (waiting up to ~tf_timeout of
  // wall time: sim time stands still in lock-step), the camera's on the robot the latest.
  bool cameraPose(const std::string& frame, const ros::Time& stamp, Eigen::Isometry3d* pose);
  void publish(const ros::TimerEvent&);
  bool onSave(ril_msgs::SaveOctomap::Request& req, ril_msgs::SaveOctomap::Response& res);
  // The grey pair's right image aligned onto the left's rows (RowAlignment), the estimate updated.
  cv::Mat alignedRight(const cv::Mat& left, const cv::Mat& right, const ril_common::StereoCamera& cam);
  void publishFrameGrid(const ros::Time& stamp);

  std::string odom_frame_;
  double tf_timeout_ = 0.5;  // s, wall
  int insert_every_ = 1;
  long frames_ = 0;
  bool changed_ = true;
  bool octomap_stale_ = true;  // changed since the tree was last published
  bool grid_every_frame_ = false;   // lock-step: obstacle_grid after every frame, stamped with it
  bool frame_grid_changed_ = true;
  nav_msgs::OccupancyGrid frame_grid_, frame_markings_;
  ros::Time last_stamp_;
  std::unique_ptr<StereoPoints> stereo_;
  std::unique_ptr<RowAlignment> rows_;  // the right image onto the left's rows
  bool aligning_ = false;               // rows_ resampling the right image (logged when it changes)
  std::unique_ptr<ObstacleMap> map_;
  std::unique_ptr<GroundMarkings> markings_;
  std::unique_ptr<ViewpointGate> viewpoints_;  // which frames the OctoMap takes

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  message_filters::Subscriber<sensor_msgs::Image> left_sub_, right_sub_;
  message_filters::Subscriber<sensor_msgs::CameraInfo> left_info_sub_, right_info_sub_;
  std::unique_ptr<message_filters::Synchronizer<Policy>> sync_;
  ros::Publisher octomap_pub_, grid_pub_, markings_pub_;
  ril_common::FrameAcknowledger ack_;
  std::unique_ptr<ril_common::FrameIntake> intake_;  // frames skipped, tf across the clock going back
  ros::ServiceServer save_srv_;
  ros::Timer publish_timer_;
};

}  // namespace obstacle_map
