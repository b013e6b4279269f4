<launch>
  <!-- anchoring_node on the simulator's stereo pair (parameters: the package README). Add
       /anchoring/frame_ack to sim_node's ~lock_step_topics to run lock-stepped. -->
  <arg name="lexicon" default="$(find ril_interpreter)/config/lexicon.yaml"/>
  <arg name="models_dir" default="$(find landmark_anchoring)/models"/>
  <arg name="lost_after" default="1.0"/>
  <arg name="reproducible" default="false" doc="wait for the robot's pose and joint frames of each frame (bags replayed exactly)"/>
  <arg name="tf_timeout" default="0.5" doc="s of wall time to wait for a frame's transforms"/>
  <arg name="route_topic" default="ril/symbolic_route" doc="the route to anchor for (route_demo: the follower's)"/>
  <arg name="map_topic" default="ril/topological_map" doc="its topological map"/>
  <arg name="queue_size" default="100" doc="stereo frames kept while one is processed; 1: the newest only (free-running)"/>
  <arg name="output" default="screen"/>
  <arg name="respawn" default="false" doc="true: respawned when it dies; false: required, its death ends the launch"/>
  <node pkg="landmark_anchoring" type="anchoring_node" name="anchoring" output="$(arg output)" required="$(eval not respawn)" respawn="$(arg respawn)" respawn_delay="1">
    <param name="lexicon" value="$(arg lexicon)"/>
    <param name="models_dir" value="$(arg models_dir)"/>
    <param name="lost_after" value="$(arg lost_after)"/>
    <param name="reproducible" value="$(arg reproducible)"/>
    <param name="tf_timeout" value="$(arg tf_timeout)"/>
    <param name="queue_size" value="$(arg queue_size)"/>
    <param name="route_topic" value="$(arg route_topic)"/>
    <param name="map_topic" value="$(arg map_topic)"/>
  </node>
</launch>
