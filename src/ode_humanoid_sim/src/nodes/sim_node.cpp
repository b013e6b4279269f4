// sim_node: the ODE humanoid in its world, with cameras, clock, tf and services (README).
#include <ros/ros.h>

#include "ode_humanoid_sim/sim_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim");
  // Held here: the last NodeHandle to go shuts ROS down, and rosconsole with it, so a start-up
  // error would not be printed if only SimRos held them.
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<ode_humanoid_sim::SimRos> sim;
  try {
    sim = std::make_unique<ode_humanoid_sim::SimRos>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node cannot start: %s", e.what());
    return 1;
  }
  sim->run();
  return 0;
}
