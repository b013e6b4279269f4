// footstep_planner_node: footstep plans to body goals on the obstacle grid, handed to the
// walking controller and re-made when the map blocks them or the goal moves (package
// README: topics, parameters, units, defaults).
#include <ros/ros.h>

#include <exception>

#include "footstep_planner/footstep_planner_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "footstep_planner");
  ros::NodeHandle nh, pnh("~");
  try {
    footstep_planner::FootstepPlannerRos node(nh, pnh);
    ros::spin();  // one thread: a map never changes under a plan being made
  } catch (const std::exception& e) {
    ROS_FATAL("footstep_planner_node: %s", e.what());
    return 1;
  }
  return 0;
}
