#include "ril_common/ros/camera_consumer.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>
#include <ros/console.h>

namespace ril_common {

StereoCamera cameraFromInfo(const sensor_msgs::CameraInfo& l, const sensor_msgs::CameraInfo& r) {
  StereoCamera c;
  c.width = static_cast<int>(l.width);
  c.height = static_cast<int>(l.height);
  c.fx = l.P[0] != 0 ? l.P[0] : l.K[0];
  c.fy = l.P[5] != 0 ? l.P[5] : l.K[4];
  c.cx = l.P[0] != 0 ? l.P[2] : l.K[2];
  c.cy = l.P[5] != 0 ? l.P[6] : l.K[5];
  c.baseline = r.P[0] != 0 ? -r.P[3] / r.P[0] : 0.0;
  if (r.width != l.width || r.height != l.height || !std::isfinite(c.baseline)) c.baseline = 0;  // not a pair
  return c;
}

cv::Mat imageOf(const sensor_msgs::Image& msg) {
  const bool colour = msg.encoding == "rgb8" || msg.encoding == "bgr8";
  if (!colour && msg.encoding != "mono8")
    throw std::invalid_argument("image encoding '" + msg.encoding + "' (expected rgb8, bgr8 or mono8)");
  const size_t channels = colour ? 3 : 1;
  if (msg.width == 0 || msg.height == 0 || msg.step < msg.width * channels || msg.data.size() < size_t(msg.step) * msg.height)
    throw std::invalid_argument("image of " + std::to_string(msg.width) + "x" + std::to_string(msg.height) + ", step " +
                                std::to_string(msg.step) + " holds " + std::to_string(msg.data.size()) + " bytes");
  cv::Mat wrapped(static_cast<int>(msg.height), static_cast<int>(msg.width), colour ? CV_8UC3 : CV_8UC1,
                  const_cast<uint8_t*>(msg.data.data()), msg.step);
  if (msg.encoding != "bgr8") return wrapped;
  cv::Mat rgb;
  cv::cvtColor(wrapped, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

StereoPair stereoPairOf(const sensor_msgs::Image& left, const sensor_msgs::Image& right,
                        const sensor_msgs::CameraInfo& left_info, const sensor_msgs::CameraInfo& right_info) {
  StereoPair p{imageOf(left), imageOf(right), cameraFromInfo(left_info, right_info)};
  const cv::Size size(p.camera.width, p.camera.height);
  if (!p.camera.valid() || p.left.size() != size || p.right.size() != size)
    throw std::invalid_argument("camera_info does not describe a rectified pair of these images");
  return p;
}

void countFrame(const std_msgs::Header& header, const std::string& consumer, FrameDrops* drops) {
  if (drops->processed(header.seq) == 0) return;
  ROS_INFO_THROTTLE(10.0, "%s: %llu of %llu frames dropped so far (they came while it was busy: the newest is taken)",
                    consumer.c_str(), static_cast<unsigned long long>(drops->dropped()),
                    static_cast<unsigned long long>(drops->dropped() + drops->processed()));
}

FrameIntake::FrameIntake(ros::NodeHandle& nh, tf2_ros::Buffer* buffer, const std::string& consumer)
    : consumer_(consumer), tf_guard_(nh, buffer) {}

bool FrameIntake::take(const std_msgs::Header& header) {
  countFrame(header, consumer_, &drops_);
  if (tf_guard_.clockWentBack())
    ROS_WARN("%s: the clock went back (a bag looped, a simulation reset): tf cleared but for its static transforms",
             consumer_.c_str());
  if (!tf_guard_.fromBeforeTheJump(header.stamp)) return true;
  ROS_WARN_THROTTLE(5.0, "%s: a frame at %.3f s from before the clock went back: skipped", consumer_.c_str(),
                    header.stamp.toSec());
  return false;
}

}  // namespace ril_common
