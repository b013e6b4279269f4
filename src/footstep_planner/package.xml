<?xml version="1.0"?>
<package format="2">
  <name>footstep_planner</name>
  <version>0.1.0</version>
  <description>
    The humanoid's footstep planning: a body path in SE(2) (OMPL) and an anytime footstep search
    (ARA*-style) on an occupancy grid, re-planning as the grid and the walk change, and the
    hand-over of the plan to the walking controller (footstep_planner_node, plan_footsteps).
  </description>
  <maintainer email="dev@example.org">route-instruction team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>ril_msgs</depend>
  <depend>ril_common</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>ompl</depend>
  <test_depend>gtest</test_depend>
  <!-- the tests: the humanoid's step limits (ode_humanoid_sim/config/step_limits.yaml) -->
  <test_depend>ode_humanoid_sim</test_depend>
</package>
