<launch>
  <!-- obstacle_map_node on the simulator's stereo pair (parameters: the package README). Add
       /obstacle_map/frame_ack to sim_node's ~lock_step_topics to run lock-stepped. -->
  <arg name="prior_map" default="" doc="a .bt file to start from; empty: none"/>
  <arg name="resolution" default="0.02"/>
  <arg name="insert_every" default="1"/>
  <arg name="grid_every_frame" default="false" doc="lock-step: obstacle_grid after every frame"/>
  <arg name="occupancy_threshold" default="0.5" doc="probability above which a voxel is occupied"/>
  <arg name="stride" default="1" doc="px: every n-th pixel of every n-th row"/>
  <arg name="tf_timeout" default="0.5" doc="s of wall time to wait for a frame's camera pose"/>
  <arg name="queue_size" default="10" doc="stereo frames kept while one is processed; 1: the newest only (free-running)"/>
  <arg name="output" default="screen"/>
  <arg name="respawn" default="false" doc="true: respawned when it dies; false: required, its death ends the launch"/>
  <node pkg="obstacle_map" type="obstacle_map_node" name="obstacle_map" output="$(arg output)" required="$(eval not respawn)" respawn="$(arg respawn)" respawn_delay="1">
    <param name="prior_map" value="$(arg prior_map)"/>
    <param name="resolution" value="$(arg resolution)"/>
    <param name="insert_every" value="$(arg insert_every)"/>
    <param name="grid_every_frame" value="$(arg grid_every_frame)"/>
    <param name="occupancy_threshold" value="$(arg occupancy_threshold)"/>
    <param name="tf_timeout" value="$(arg tf_timeout)"/>
    <param name="queue_size" value="$(arg queue_size)"/>
    <param name="stride" value="$(arg stride)"/>
  </node>
</launch>
