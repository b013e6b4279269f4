<launch>
  <!-- The playback of tests/pytest/test_anchoring_rosbag.py: anchoring_node alone, on the
       bag's clock (rosbag play with its clock option). -->
  <param name="use_sim_time" value="true"/>
  <include file="$(find landmark_anchoring)/launch/anchoring.launch">
    <arg name="output" value="log"/>
    <arg name="reproducible" value="true"/>
  </include>
</launch>
