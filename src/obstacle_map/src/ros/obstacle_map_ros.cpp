#include "obstacle_map/obstacle_map_ros.h"

#include <cmath>
#include <stdexcept>

#include "obstacle_map/msg_conversion.h"
#include "ril_common/ros/camera_consumer.h"
#include "ril_common/ros/msg_conversion.h"
#include "ril_common/ros/params.h"

namespace obstacle_map {

using ril_common::positiveParam;

ObstacleMapRos::ObstacleMapRos(ros::NodeHandle nh, ros::NodeHandle pnh) : tf_listener_(tf_buffer_) {
  intake_ = std::make_unique<ril_common::FrameIntake>(nh, &tf_buffer_, "obstacle_map");
  odom_frame_ = pnh.param<std::string>("odom_frame", "odom");
  tf_timeout_ = positiveParam(pnh, "tf_timeout", 0.5);
  insert_every_ = positiveParam(pnh, "insert_every", 1);
  grid_every_frame_ = pnh.param("grid_every_frame", false);

  // Each option's private parameter, its default the option's own.
  const auto read = [&pnh](const char* name, auto* value) { *value = pnh.param(name, *value); };
  StereoOptions so;
  read("num_disparities", &so.num_disparities);
  read("block_size", &so.block_size);
  read("uniqueness_ratio", &so.uniqueness_ratio);
  read("min_texture", &so.min_texture);
  read("min_depth", &so.min_depth);
  read("max_depth", &so.max_depth);
  read("stride", &so.stride);
  stereo_ = std::make_unique<StereoPoints>(so);  // validates

  RowAlignmentOptions ro;
  read("row_alignment", &ro.enabled);
  read("row_alignment_window", &ro.window);
  read("row_alignment_every", &ro.every);
  read("row_alignment_min_shift", &ro.min_shift);
  rows_ = std::make_unique<RowAlignment>(ro);  // validates

  ObstacleMapOptions mo;
  read("resolution", &mo.resolution);
  read("max_range", &mo.max_range);
  read("ground_height", &mo.ground_height);
  read("discretize", &mo.discretize);
  read("prob_hit", &mo.prob_hit);
  read("prob_miss", &mo.prob_miss);
  read("occupancy_threshold", &mo.occupancy_threshold);
  read("min_obstacle_height", &mo.projection.min_height);
  read("max_obstacle_height", &mo.projection.max_height);
  map_ = std::make_unique<ObstacleMap>(mo);  // validates
  const std::string prior = pnh.param<std::string>("prior_map", "");
  if (!prior.empty()) {
    map_->load(prior);
    ROS_INFO("obstacle_map: prior map %s (%zu nodes, %.3f m)", prior.c_str(), map_->tree().size(),
             map_->tree().getResolution());
  }
  GroundMarkingOptions go;
  read("marking_resolution", &go.resolution);
  read("marking_max_range", &go.max_range);
  read("marking_min_value", &go.min_value);
  read("marking_max_saturation", &go.max_saturation);
  read("marking_disparity_tolerance", &go.disparity_tolerance);
  read("marking_stride", &go.stride);
  read("marking_min_hits", &go.min_hits);
  read("marking_min_share", &go.min_share);
  markings_ = std::make_unique<GroundMarkings>(go);  // validates
  ViewpointOptions vo;
  read("viewpoint_min_distance", &vo.min_distance);
  read("viewpoint_min_angle", &vo.min_angle);
  viewpoints_ = std::make_unique<ViewpointGate>(vo);  // validates

  const int queue = pnh.param("queue_size", 10);
  left_sub_.subscribe(nh, "stereo/left/image_raw", queue);
  right_sub_.subscribe(nh, "stereo/right/image_raw", queue);
  left_info_sub_.subscribe(nh, "stereo/left/camera_info", queue);
  right_info_sub_.subscribe(nh, "stereo/right/camera_info", queue);
  sync_ = std::make_unique<message_filters::Synchronizer<Policy>>(Policy(queue), left_sub_, right_sub_, left_info_sub_,
                                                                    right_info_sub_);
  sync_->registerCallback(&ObstacleMapRos::onFrame, this);
  octomap_pub_ = nh.advertise<ril_msgs::Octomap>("octomap_binary", 1, true);
  grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("obstacle_grid", 1, true);
  markings_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("ground_markings", 1, true);
  ack_ = ril_common::FrameAcknowledger(nh, pnh, "obstacle_map/frame_ack");
  save_srv_ = pnh.advertiseService("save_octomap", &ObstacleMapRos::onSave, this);
  publish_timer_ = nh.createTimer(ros::Duration(1.0 / positiveParam(pnh, "publish_rate", 2.0)), &ObstacleMapRos::publish, this);
  if (!prior.empty()) publish(ros::TimerEvent());
}

bool ObstacleMapRos::cameraPose(const std::string& frame, const ros::Time& stamp, Eigen::Isometry3d* pose) {
  // The camera at the frame's very stamp: the simulator publishes the robot's state at it
  // before the frame (robot_state_publisher passes it on, sim.launch), so every run inserts
  // the frame from the same pose. Waits in wall time: in lock-step sim time stands still.
  if (stamp.isZero()) {  // tf would answer with its latest transform, whichever that is
    ROS_INFO_ONCE("obstacle_map: a frame stamped 0 (a simulation's first, before its clock) has no pose; skipped");
    return false;
  }
  std::string error;
  if (!ril_common::waitForTransform(tf_buffer_, odom_frame_, frame, stamp, tf_timeout_, &error)) {
    ROS_WARN_THROTTLE(5.0, "obstacle_map: no transform %s -> %s at %.3f s (%s); frame skipped", odom_frame_.c_str(),
                      frame.c_str(), stamp.toSec(), error.c_str());
    return false;
  }
  *pose = ril_common::isometryFromMsg(tf_buffer_.lookupTransform(odom_frame_, frame, stamp).transform);
  return true;
}

void ObstacleMapRos::onFrame(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right,
                             const sensor_msgs::CameraInfoConstPtr& left_info,
                             const sensor_msgs::CameraInfoConstPtr& right_info) {
  const ros::Time stamp = left->header.stamp;
  if (!intake_->take(left->header)) return;
  if (frames_++ % insert_every_ != 0) {
    publishFrameGrid(stamp);
    ack_.acknowledge(stamp);
    return;
  }
  try {
    const ril_common::StereoPair pair = ril_common::stereoPairOf(*left, *right, *left_info, *right_info);
    const cv::Mat &l = pair.left, &r = pair.right;
    const ril_common::StereoCamera& cam = pair.camera;
    Eigen::Isometry3d pose;
    if (cameraPose(left->header.frame_id, stamp, &pose)) {
      const cv::Mat l_grey = greyImage(l, "left");
      const cv::Mat disparity = stereo_->disparity(l_grey, alignedRight(l_grey, greyImage(r, "right"), cam));
      const Eigen::Vector3d o = pose.translation();
      // The OctoMap takes new views only (viewpoint_gate.h); the markings every frame.
      const InsertStats s = viewpoints_->accept(pose)
                                ? map_->insert(stereo_->points(disparity, cam, pose), octomap::point3d(o.x(), o.y(), o.z()))
                                : InsertStats{};
      // Markings need colour: a mono8 pair gives none.
      const MarkingStats m = l.channels() == 3 ? markings_->insert(l, disparity, cam, pose) : MarkingStats{};
      ROS_DEBUG("obstacle_map: %zu obstacle and %zu ground points, %zu of %zu ground pixels markings at %.3f s",
                s.obstacle_points, s.ground_points, m.marking_pixels, m.ground_pixels, stamp.toSec());
      changed_ = frame_grid_changed_ = true;
      last_stamp_ = stamp;
    }
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "obstacle_map: %s; frame skipped", e.what());
  }
  publishFrameGrid(stamp);
  ack_.acknowledge(stamp);
}

cv::Mat ObstacleMapRos::alignedRight(const cv::Mat& left, const cv::Mat& right, const ril_common::StereoCamera& cam) {
  if (!rows_->options().enabled) return right;
  const RowMisalignment& e = rows_->observe(left, right, cam);
  const bool aligning = rows_->aligns(cam);
  if (aligning != aligning_)
    ROS_INFO("obstacle_map: the right camera's rows are off the left's by a pitch of %.2e rad and a roll of %.2e rad "
             "(%d corners): %s", e.pitch, e.roll, e.tracks, aligning ? "aligning them" : "matched as they come");
  aligning_ = aligning;
  return rows_->align(right, cam);
}

void ObstacleMapRos::publishFrameGrid(const ros::Time& stamp) {
  if (!grid_every_frame_) return;
  // Before the frame's acknowledgement, so that a planner waiting for the grid of this frame
  // gets one for every frame; projected again only when the tree changed. The markings first:
  // a follower acts on the frame once its obstacle grid is in.
  if (frame_grid_changed_ || frame_grid_.data.empty()) {
    frame_grid_ = ril_common::gridToMsg(map_->project(), odom_frame_, stamp);
    frame_markings_ = ril_common::gridToMsg(markings_->grid(), odom_frame_, stamp);
  }
  frame_grid_changed_ = false;
  frame_markings_.header.stamp = stamp;
  markings_pub_.publish(frame_markings_);
  frame_grid_.header.stamp = stamp;
  grid_pub_.publish(frame_grid_);
}

void ObstacleMapRos::publish(const ros::TimerEvent&) {
  const ros::Time stamp = last_stamp_.isZero() ? ros::Time::now() : last_stamp_;
  // The whole tree's serialisation was a tenth of the node's time in a route: only for someone
  // listening (one who comes later gets it at the next tick: the topic is latched).
  octomap_stale_ = octomap_stale_ || changed_;
  if (octomap_stale_ && octomap_pub_.getNumSubscribers() > 0) {
    octomap_pub_.publish(toMsg(*map_, odom_frame_, stamp));
    octomap_stale_ = false;
  }
  if (!changed_) return;
  changed_ = false;
  if (grid_every_frame_) return;  // the grids went out with their frames
  markings_pub_.publish(ril_common::gridToMsg(markings_->grid(), odom_frame_, stamp));
  grid_pub_.publish(ril_common::gridToMsg(map_->project(), odom_frame_, stamp));
}

bool ObstacleMapRos::onSave(ril_msgs::SaveOctomap::Request& req, ril_msgs::SaveOctomap::Response& res) {
  std::string error;
  res.success = !req.path.empty() && map_->save(req.path, &error);
  res.message = res.success ? "wrote " + req.path + " (" + std::to_string(map_->tree().size()) + " nodes, " +
                                  std::to_string(map_->tree().getResolution()) + " m)"
                            : (req.path.empty() ? "empty path" : error);
  return true;
}

}  // namespace obstacle_map
