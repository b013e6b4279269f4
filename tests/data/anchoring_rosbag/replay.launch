<launch>
  <!-- The playback of tests/pytest/test_anchoring_rosbag.py: anchoring_node and
       obstacle_map_node alone, on the bag's clock (rosbag play with its clock option). Without
       lock-step a node may fall behind the bag: their queues hold every frame of the walk, and
       the bag plays at half speed so that neither falls behind by more than tf's 10 s cache. -->
  <param name="use_sim_time" value="true"/>
  <param name="anchoring/queue_size" value="400"/>
  <include file="$(find landmark_anchoring)/launch/anchoring.launch">
    <arg name="output" value="log"/>
    <arg name="reproducible" value="true"/>
  </include>
  <param name="obstacle_map/queue_size" value="400"/>
  <include file="$(find obstacle_map)/launch/obstacle_map.launch">
    <arg name="output" value="log"/>
    <arg name="grid_every_frame" value="true"/>
  </include>
</launch>
