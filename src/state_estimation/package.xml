<?xml version="1.0"?>
<package format="2">
  <name>state_estimation</name>
  <version>0.1.0</version>
  <description>
    The robot's state from its own sensors (issue 18), ROS-free: the torso's attitude from the
    raw IMU (a complementary filter with the gyroscope's bias) and the leg-kinematic odometry
    with the stance foot from the foot force sensors.
  </description>
  <maintainer email="dev@example.org">route-instruction team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
</package>
