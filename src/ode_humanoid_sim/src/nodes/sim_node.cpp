// sim_node: the ODE humanoid in its world, with cameras, clock, tf and services (README).
#include <ros/ros.h>

#include "ode_humanoid_sim/sim_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim");
  std::unique_ptr<ode_humanoid_sim::SimRos> sim;
  try {
    sim = std::make_unique<ode_humanoid_sim::SimRos>(ros::NodeHandle(), ros::NodeHandle("~"));
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node cannot start: %s", e.what());
    return 1;
  }
  sim->run();
  return 0;
}
