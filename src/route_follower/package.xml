<?xml version="1.0"?>
<package format="2">
  <name>route_follower</name>
  <version>0.1.0</version>
  <description>
    The paper's action anchoring: a symbolic route's actions grounded, one after the other, into
    navigation goals for the footstep planner from the robot's odometry, its obstacle grid and
    the landmarks it anchors (route_follower_node, the follow_route action, ril_follow).
  </description>
  <maintainer email="dev@example.org">route-instruction team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>ril_msgs</depend>
  <depend>ril_common</depend>
  <depend>nlohmann-json-dev</depend>
  <!-- ril_follow (Python) and its module route_follower.ros_graph -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <!-- the follower tests read routes with the interpreter core -->
  <test_depend>ril_interpreter</test_depend>
  <test_depend>gtest</test_depend>
</package>
