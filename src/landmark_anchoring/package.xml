<?xml version="1.0"?>
<package format="2">
  <name>landmark_anchoring</name>
  <version>0.1.0</version>
  <description>Landmark recognition in stereo images (hue histograms, SIFT, contours, texture),
    stereo localisation and perceptual anchoring via conceptual spaces (knoxels, predicate
    grounding g, sensor model h, anchors that are found, tracked, lost and reacquired), with the
    route's relations resolving ambiguity. ROS-free core library and the node anchoring_node.</description>
  <maintainer email="dev@example.org">RIL stack developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>libopencv-dev</depend>
  <depend>eigen</depend>
  <depend>ril_interpreter</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>message_filters</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>ril_msgs</depend>
  <depend>ril_common</depend>
  <test_depend>gtest</test_depend>
  <!-- the recognition tests and the bench: the simulator's renderer of the city -->
  <test_depend>ode_humanoid_sim</test_depend>
</package>
