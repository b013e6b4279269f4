<?xml version="1.0"?>
<package format="2">
  <name>ril_system_tests</name>
  <version>0.1.0</version>
  <description>Cross-package rostest suites of the route instruction stack and their data
    (the paper's golden example). Linked into the workspace as src/ril_system_tests.</description>
  <maintainer email="dev@example.org">RIL stack developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>ril_msgs</test_depend>
  <test_depend>ril_interpreter</test_depend>
  <test_depend>ode_humanoid_sim</test_depend>
  <test_depend>landmark_anchoring</test_depend>

  <test_depend>footstep_planner</test_depend>
  <test_depend>obstacle_map</test_depend>
  <test_depend>route_follower</test_depend>
  <!-- city_judge.py reads the world with route_evaluation.city_world -->
  <test_depend>route_evaluation</test_depend>
  <test_depend>python3-selenium</test_depend>
</package>
