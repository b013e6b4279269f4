<?xml version="1.0"?>
<package format="2">
  <name>obstacle_map</name>
  <version>0.1.0</version>
  <description>
    The robot's obstacle model from its stereo camera: points from block matching, an OctoMap
    of them in odom, its projection to an obstacle grid for the footstep planner, and the
    ground markings (obstacle_map_node).
  </description>
  <maintainer email="dev@example.org">route-instruction team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>message_filters</depend>
  <depend>tf2_ros</depend>
  <depend>ril_msgs</depend>
  <depend>ril_common</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>octomap</depend>
  <depend>dynamic-edt-3d</depend>
  <test_depend>gtest</test_depend>
  <!-- the tests and the bench: the simulator's renderer of the city and anchoring's test views -->
  <test_depend>ode_humanoid_sim</test_depend>
  <test_depend>landmark_anchoring</test_depend>
</package>
