<?xml version="1.0"?>
<package format="2">
  <name>ril_msgs</name>
  <version>0.1.0</version>
  <description>Messages, services and actions of the route instruction stack: symbolic routes
    (the CRIL-like script of the paper's Fig. 4), diagnostics and topological route maps.</description>
  <maintainer email="dev@example.org">RIL stack developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
