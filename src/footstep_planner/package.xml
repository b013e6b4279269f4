<?xml version="1.0"?>
<package format="2">
  <name>footstep_planner</name>
  <version>0.1.0</version>
  <description>
    Motion processing of the route-following humanoid: an OctoMap obstacle model built from
    stereo, a body path in SE(2) (OMPL), an anytime footstep search (ARA*-style) with
    re-planning, and the grounding of symbolic route actions into navigation goals.
  </description>
  <maintainer email="dev@example.org">route-instruction team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
  <depend>message_filters</depend>
  <depend>ril_msgs</depend>
  <depend>ode_humanoid_sim</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>libpng-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>ompl</depend>
  <depend>octomap</depend>
  <depend>dynamic-edt-3d</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>tf2</depend>
  <!-- route_report (Python): the report node and its module footstep_planner.report -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>ril_interpreter</exec_depend>
  <!-- the route follower tests read routes with the interpreter core -->
  <build_depend>ril_interpreter</build_depend>
  <test_depend>ril_interpreter</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
</package>
