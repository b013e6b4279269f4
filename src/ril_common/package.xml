<?xml version="1.0"?>
<package format="2">
  <name>ril_common</name>
  <version>0.1.0</version>
  <description>
    The vocabulary the stack's subsystems share: ground poses, footsteps and step limits, input
    errors, the stereo camera model, 2-D occupancy grids and their map files (ROS-free); the
    frame consumer's side of the simulator's lock-step, the stereo topics and the message
    conversions of these types (ril_common_ros). Depends on no subsystem.
  </description>
  <maintainer email="dev@example.org">route-instruction team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <depend>libpng-dev</depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>ril_msgs</depend>
  <test_depend>gtest</test_depend>
</package>
