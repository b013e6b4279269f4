<launch>
  <!-- A recorded route run (launch/route_demo.launch record:=true) played back into anchoring
       and the route follower alone (tests/pytest/test_route_replay.py): the interpreter reads
       the route again, anchoring sees the bag's stereo pair and tf, the follower decides from
       the new anchors and the bag's odometry, walking and planner statuses, obstacle grids and
       ground markings,
       and sends no goals (~replay). The bag is played by tests/scripts/route_replay_driver.py. -->
  <param name="use_sim_time" value="true"/>
  <group ns="ril">
    <node pkg="ril_interpreter" type="ril_interpreter_node" name="interpreter"/>
  </group>
  <include file="$(find landmark_anchoring)/launch/anchoring.launch">
    <arg name="reproducible" value="true"/>
    <arg name="tf_timeout" value="5.0"/>
    <arg name="route_topic" value="/route_follower/route"/>
    <arg name="map_topic" value="/route_follower/topological_map"/>
  </include>
  <include file="$(find route_follower)/launch/route_follower.launch">
    <arg name="wait_for_map" value="true"/>
    <arg name="replay" value="true"/>
  </include>
</launch>
