<launch>
  <!-- The simulator headless with its link frames on tf: sim_node (parameters: the package
       README) and robot_state_publisher, on sim time. -->
  <arg name="world" default="" doc="SDF world file; empty: flat ground only"/>
  <arg name="seed" default="1"/>
  <arg name="real_time_factor" default="0" doc="0: as fast as possible"/>
  <arg name="cameras" default="true"/>
  <arg name="image_width" default="320"/>
  <arg name="image_height" default="240"/>
  <arg name="lock_step_topics" default="[]" doc="FrameAck topics of the frame consumers"/>
  <arg name="lock_step_overlap" default="false" doc="lock-step: step on to the next frame while the consumers work on this one (their answers take effect at its stamp)"/>
  <arg name="start_x" default="0"/>
  <arg name="start_y" default="0"/>
  <arg name="start_yaw" default="0"/>
  <arg name="exact_odometry" default="false" doc="odom without drift (the package README)"/>
  <arg name="startup_settle" default="0.0" doc="lock-step: s of wall time the first frame waits once the consumers are up"/>
  <arg name="heading_gain" default="0.0" doc="torso heading error into the swing hip yaw"/>
  <arg name="required" default="true" doc="false: the launch goes on when sim_node dies (the route demo: the follower says the simulator is lost and the report is written)"/>
  <arg name="sensors" default="" doc="a YAML file of sim_node's sensor parameters (the package README) over their defaults, e.g. config/sensors_twice_the_noise.yaml; empty: the defaults"/>

  <param name="use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find ode_humanoid_sim)/urdf/humanoid.urdf"/>
  <node pkg="ode_humanoid_sim" type="sim_node" name="sim" output="screen" required="$(arg required)">
    <param name="world_file" value="$(arg world)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="lock_step_overlap" value="$(arg lock_step_overlap)"/>
    <param name="cameras" value="$(arg cameras)"/>
    <param name="image_width" value="$(arg image_width)"/>
    <param name="image_height" value="$(arg image_height)"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="$(arg start_yaw)"/>
    <param name="exact_odometry" value="$(arg exact_odometry)"/>
    <param name="startup_settle" value="$(arg startup_settle)"/>
    <param name="heading_gain" value="$(arg heading_gain)"/>
    <rosparam param="lock_step_topics" subst_value="true">$(arg lock_step_topics)</rosparam>
    <rosparam if="$(eval arg('sensors') != '')" command="load" file="$(arg sensors)"/>
  </node>
  <!-- Every joint state on tf (its default 50 Hz would drop some of sim_node's 100 Hz, among
       them the one at a frame's stamp, which the frame consumers look the cameras up at). -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher" required="true">
    <param name="publish_frequency" value="1000"/>
  </node>
</launch>
