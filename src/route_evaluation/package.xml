<?xml version="1.0"?>
<package format="2">
  <name>route_evaluation</name>
  <version>0.1.0</version>
  <description>
    The evaluation of a route-following run, from the simulator's truth (never the robot's
    side): the city read from the world file (route_evaluation.city_world) for the judges and
    the report, and route_report, which writes the run's report (route_evaluation.report).
  </description>
  <maintainer email="dev@example.org">route-instruction team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>ril_msgs</exec_depend>
  <exec_depend>ril_interpreter</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
</package>
