<launch>
  <!-- route_follower_node: the follow_route action (parameters: the package README). It needs
       the interpreter (ril/), anchoring and footstep_planner_node. Add
       /route_follower/frame_ack to sim_node's ~lock_step_topics and set lock_step to run
       lock-stepped. -->
  <arg name="lock_step" default="false"/>
  <arg name="wait_for_map" default="false" doc="lock-step: act on a frame with its obstacle grid"/>
  <arg name="replay" default="false" doc="a recorded run played back: no goals sent"/>
  <arg name="output" default="screen"/>
  <arg name="respawn" default="false" doc="true: respawned when it dies; false: required, its death ends the launch"/>
  <node pkg="route_follower" type="route_follower_node" name="route_follower" output="$(arg output)" required="$(eval not respawn)" respawn="$(arg respawn)" respawn_delay="1">
    <param name="lock_step" value="$(arg lock_step)"/>
    <param name="wait_for_map" value="$(arg wait_for_map)"/>
    <param name="replay" value="$(arg replay)"/>
    <remap from="stop_walking" to="/sim/stop_walking"/>
  </node>
</launch>
