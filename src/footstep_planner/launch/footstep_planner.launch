<launch>
  <!-- footstep_planner_node for the simulated humanoid (parameters: the package README). It
       hands its plans to sim_node's walking controller (/sim/execute_plan). Add
       /footstep_planner/frame_ack to sim_node's ~lock_step_topics and set lock_step to run
       lock-stepped. -->
  <arg name="footsteps" default="$(find footstep_planner)/config/footsteps_humanoid.yaml"/>
  <arg name="time_budget" default="0.2" doc="s of wall time per plan; 0: none, max_expansions alone bounds it (needs max_expansions > 0 and lock_step)"/>
  <arg name="max_expansions" default="0" doc="bound by expansions (deterministic plans); 0: none"/>
  <arg name="lock_step" default="false"/>
  <arg name="wait_for_map" default="false" doc="lock-step: acknowledge a frame only once its obstacle grid came"/>
  <arg name="failure_dir" default="" doc="save the map of every failed plan there"/>
  <arg name="output" default="screen"/>
  <arg name="respawn" default="false" doc="true: respawned when it dies; false: required, its death ends the launch"/>
  <node pkg="footstep_planner" type="footstep_planner_node" name="footstep_planner" output="$(arg output)" required="$(eval not respawn)" respawn="$(arg respawn)" respawn_delay="1">
    <param name="footsteps" value="$(arg footsteps)"/>
    <param name="time_budget" value="$(arg time_budget)"/>
    <param name="max_expansions" value="$(arg max_expansions)"/>
    <param name="lock_step" value="$(arg lock_step)"/>
    <param name="wait_for_map" value="$(arg wait_for_map)"/>
    <param name="failure_dir" value="$(arg failure_dir)"/>
    <remap from="execute_plan" to="/sim/execute_plan"/>
  </node>
</launch>
