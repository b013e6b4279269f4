<launch>
  <!-- The live run of tests/pytest/test_anchoring_rosbag.py: sim_node (paused until the test
       starts it, lock-stepped with anchoring_node and obstacle_map_node), robot_state_publisher,
       anchoring_node, obstacle_map_node (its grid after every frame). The test records the bag
       itself. -->
  <arg name="world"/>
  <param name="use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find ode_humanoid_sim)/urdf/humanoid.urdf"/>
  <node pkg="ode_humanoid_sim" type="sim_node" name="sim" output="log" required="true">
    <param name="world_file" value="$(arg world)"/>
    <param name="seed" value="5"/>
    <param name="start_x" value="0.2"/>
    <param name="start_y" value="2.0"/>
    <param name="start_yaw" value="-0.35"/>
    <param name="paused" value="true"/>
    <rosparam param="lock_step_topics">[/anchoring/frame_ack, /obstacle_map/frame_ack]</rosparam>
  </node>
  <!-- Every joint state's frames (not throttled to 50 Hz): the node takes the camera's pose at
       exactly the robot's pose time, live and from the bag. -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="1000"/>
  </node>
  <include file="$(find landmark_anchoring)/launch/anchoring.launch">
    <arg name="output" value="log"/>
    <arg name="reproducible" value="true"/>
  </include>
  <include file="$(find obstacle_map)/launch/obstacle_map.launch">
    <arg name="output" value="log"/>
    <arg name="grid_every_frame" value="true"/>
  </include>
</launch>
