<?xml version="1.0"?>
<package format="2">
  <name>route_grounding</name>
  <version>0.1.0</version>
  <description>Route grounding that generalises (issue 16): a ROS-free, seeded generator of
    random routes through a world's street grid, each told with the Table 1 forms of RIL and
    in controlled English, with the start pose, the expected destination and the forms used.</description>
  <maintainer email="dev@example.org">RIL stack developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>ode_humanoid_sim</depend>
  <depend>eigen</depend>
  <test_depend>ril_interpreter</test_depend>
  <test_depend>yaml-cpp</test_depend>
  <test_depend>gtest</test_depend>
</package>
