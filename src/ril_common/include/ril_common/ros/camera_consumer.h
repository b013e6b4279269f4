// The camera consumer's side of sim_node's stereo topics (left/right image and camera_info):
// their messages as the ROS-free cores take them, and the frames a consumer skipped.
#pragma once

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <opencv2/core.hpp>

#include <string>

#include "ril_common/frame_drops.h"
#include "ril_common/ros/tf_jump_guard.h"
#include "ril_common/stereo_camera.h"

namespace ril_common {

// The rectified pair's K/P (invalid, i.e. !valid(), if the two infos do not describe one).
StereoCamera cameraFromInfo(const sensor_msgs::CameraInfo& left, const sensor_msgs::CameraInfo& right);
// The image as a cv::Mat (rgb8 and mono8 share the message's data, bgr8 is copied to RGB);
// std::invalid_argument naming the encoding, or the size and step at fault (a message whose
// data is shorter than they say is never read beyond its end).
cv::Mat imageOf(const sensor_msgs::Image& msg);

// One frame of the pair: both images (imageOf) and the camera (cameraFromInfo);
// std::invalid_argument as imageOf's, or if the infos do not describe a rectified pair of these
// images.
struct StereoPair {
  cv::Mat left, right;
  StereoCamera camera;
};
StereoPair stereoPairOf(const sensor_msgs::Image& left, const sensor_msgs::Image& right,
                        const sensor_msgs::CameraInfo& left_info, const sensor_msgs::CameraInfo& right_info);

// The frame of `header` processed by `consumer`: the frames it skipped (by header.seq) counted
// in `drops` and logged, throttled. A consumer that takes the newest frame only (~queue_size 1,
// free-running) drops those that come while it is busy.
void countFrame(const std_msgs::Header& header, const std::string& consumer, FrameDrops* drops);

// A stereo consumer's first look at each frame: the frames it skipped counted (countFrame), its
// tf across the clock going back (TfJumpGuard, logged), and whether to take the frame at all
// (false: one of the time before the clock went back).
class FrameIntake {
 public:
  FrameIntake(ros::NodeHandle& nh, tf2_ros::Buffer* buffer, const std::string& consumer);
  bool take(const std_msgs::Header& header);

 private:
  std::string consumer_;
  FrameDrops drops_;
  TfJumpGuard tf_guard_;
};

}  // namespace ril_common
