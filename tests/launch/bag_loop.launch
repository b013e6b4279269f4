<launch>
  <!-- A recorded route run (launch/route_demo.launch record:=true) played back at twice its
       rate and looped into anchoring and the obstacle map alone, with the run's parameters
       (tests/pytest/test_route_replay.py, tests/scripts/bag_loop_driver.py): the bag gives
       the stereo pair, tf and the route anchoring anchors for. -->
  <param name="use_sim_time" value="true"/>
  <include file="$(find landmark_anchoring)/launch/anchoring.launch">
    <arg name="reproducible" value="true"/>
    <arg name="tf_timeout" value="5.0"/>
    <arg name="route_topic" value="/route_follower/route"/>
    <arg name="map_topic" value="/route_follower/topological_map"/>
  </include>
  <include file="$(find obstacle_map)/launch/obstacle_map.launch">
    <arg name="grid_every_frame" value="true"/>
    <arg name="occupancy_threshold" value="0.8"/>
    <arg name="tf_timeout" value="5.0"/>
    <arg name="stride" value="2"/>
  </include>
</launch>
