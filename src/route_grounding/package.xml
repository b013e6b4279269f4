<?xml version="1.0"?>
<package format="2">
  <name>route_grounding</name>
  <version>0.1.0</version>
  <description>Route grounding that generalises (issue 16): a ROS-free, seeded generator of
    random routes through a world's street grid, each told with the Table 1 forms of RIL and
    in controlled English, with the start pose, the expected destination and the forms used;
    and a ROS-free grounding harness that runs a route through the real interpreter, anchoring
    and route follower cores without physics or rendering (a perception stand-in from the
    world's ground truth), with a benchmark of arrival per form and context.</description>
  <maintainer email="dev@example.org">RIL stack developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>ode_humanoid_sim</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>ril_interpreter</depend>
  <depend>landmark_anchoring</depend>
  <depend>route_follower</depend>
  <depend>ril_common</depend>
  <test_depend>gtest</test_depend>
</package>
