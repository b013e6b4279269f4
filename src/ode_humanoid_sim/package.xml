<?xml version="1.0"?>
<package format="2">
  <name>ode_humanoid_sim</name>
  <version>0.1.0</version>
  <description>ODE simulator of a small humanoid in the miniature city: URDF robot (urdfdom),
    SDF world (libsdformat), OSMesa stereo cameras, ROS interface. ROS-free core library.</description>
  <maintainer email="dev@example.org">RIL stack developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>liburdfdom-dev</depend>
  <depend>libode-dev</depend>
  <depend>assimp</depend>
  <depend>eigen</depend>
  <depend>sdformat</depend>
  <depend>libosmesa6-dev</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>image_transport</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_srvs</depend>
  <depend>ril_msgs</depend>
  <depend>ril_common</depend>
  <depend>state_estimation</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>gtest</test_depend>
</package>
