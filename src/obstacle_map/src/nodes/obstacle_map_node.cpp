// obstacle_map_node: the OctoMap obstacle model built from the stereo pair, published as a
// binary octomap message and as a 2-D obstacle grid (package README: topics, parameters,
// units, defaults).
#include <opencv2/core.hpp>
#include <ros/ros.h>

#include <exception>

#include "obstacle_map/obstacle_map_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "obstacle_map");
  cv::setNumThreads(1);  // one frame at a time, deterministic
  ros::NodeHandle nh, pnh("~");
  try {
    obstacle_map::ObstacleMapRos node(nh, pnh);
    ros::spin();  // one thread: frames in order, publishing between them
  } catch (const std::exception& e) {
    ROS_FATAL("obstacle_map_node: %s", e.what());
    return 1;
  }
  return 0;
}
