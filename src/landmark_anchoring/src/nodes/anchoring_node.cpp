// anchoring_node: landmark recognition and perceptual anchoring on the stereo pair
// (landmark_anchoring README: topics, parameters, units, defaults).
#include <opencv2/core.hpp>
#include <ros/ros.h>

#include <exception>

#include "landmark_anchoring/anchoring_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "anchoring");
  cv::setNumThreads(1);  // one frame at a time, deterministic: the same anchors on any machine
  ros::NodeHandle nh, pnh("~");
  try {
    landmark_anchoring::AnchoringRos node(nh, pnh);
    ros::spin();  // one thread: frames in order
  } catch (const std::exception& e) {
    ROS_FATAL("anchoring_node: %s", e.what());
    return 1;
  }
  return 0;
}
