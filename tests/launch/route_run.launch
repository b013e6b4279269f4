<launch>
  <!-- One acceptance run of issue 7 (tests/route_*.test): the whole stack of
       launch/route_demo.launch on a route of tests/data/routes, judged by
       tests/scripts/test_route_run.py from the ground truth and the world file. The start pose
       must be the metadata's (the judge checks). -->
  <arg name="name"/>
  <arg name="route" doc="route file (RIL or English), as the metadata's 'route'"/>
  <arg name="meta" doc="the route's metadata, tests/data/routes/NAME.yaml"/>
  <arg name="start_x"/>
  <arg name="start_y"/>
  <arg name="start_yaw"/>
  <arg name="world" default="$(dirname)/../../worlds/miniature_city.world"/>
  <arg name="unrecognisable" default="false" doc="judge by the metadata's 'unrecognisable' run"/>
  <arg name="output_dir" default="/tmp/route_run_$(arg name)" doc="the run's report"/>
  <arg name="time_limit" default="1200"/>
  <arg name="seed" default="1"/>
  <arg name="sensors" default="" doc="sim_node's sensor parameters over their defaults (sim.launch)"/>
  <arg name="kill" default="[]" doc="faults: nodes killed mid-route, [NODE@STEPS, ...] (test_route_run.py)"/>
  <arg name="respawn" default="false" doc="route_demo's: respawn the obstacle map, anchoring and the planner"/>
  <arg name="lock_step" default="true" doc="route_demo's: false runs free, at rtf (real time by default)"/>
  <arg name="rtf" default="0" doc="route_demo's: the simulation's real-time factor"/>
  <arg name="overlap" default="true" doc="route_demo's: the lock-step overlapped"/>
  <include file="$(dirname)/../../launch/route_demo.launch">
    <arg name="route" value="$(arg route)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="sensors" value="$(arg sensors)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="lock_step" value="$(arg lock_step)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="overlap" value="$(arg overlap)"/>
    <!-- the test sends the route and ends the run, not ril_follow and the report -->
    <arg name="end_with_report" value="false"/>
    <arg name="send_route" value="false"/>
  </include>
  <test test-name="$(arg name)" pkg="ril_system_tests" type="test_route_run.py" time-limit="$(arg time_limit)">
    <param name="route_meta" value="$(arg meta)"/>
    <param name="route_file" value="$(arg route)"/>
    <param name="unrecognisable" value="$(arg unrecognisable)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <rosparam param="kill" subst_value="true">$(arg kill)</rosparam>
  </test>
</launch>
