<?xml version="1.0"?>
<package format="2">
  <name>ril_interpreter</name>
  <version>0.1.0</version>
  <description>The instruction interpreter of the route instruction language (RIL) and its
    controlled-English front end: parser, lexicon, syntactic analysis, segmentation, symbolic
    script (paper Fig. 4) and topological route map. ROS-free core, ROS node and CLI.</description>
  <maintainer email="dev@example.org">RIL stack developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>ril_msgs</depend>
  <depend>yaml-cpp</depend>
  <depend>graphviz</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>libcairo2-dev</depend>
  <depend>tinyxml2</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
