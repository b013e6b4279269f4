// route_follower_node: the follow_route action server, grounding each symbolic action of a
// route into walking goals for the footstep planner (package README: topics, parameters).
#include <ros/ros.h>

#include <exception>

#include "route_follower/route_follower_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "route_follower");
  ros::NodeHandle nh, pnh("~");
  try {
    route_follower::RouteFollowerRos node(nh, pnh);
    ros::spin();  // one thread: frames, goals and results in order
  } catch (const std::exception& e) {
    ROS_FATAL("route_follower_node: %s", e.what());
    return 1;
  }
  return 0;
}
