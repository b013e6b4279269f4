<launch>
  <!-- The route demo (README.md, first command): the whole stack of the paper's Fig. 1,
       headless. The simulator walks the humanoid through the city; the interpreter reads the
       route; anchoring and the OctoMap see the city through the stereo pair; the route
       follower grounds each symbolic action into goals for the footstep planner. ril_follow
       sends the route and shows the progress; route_report writes the report into
       output_dir when the route ends, and the launch ends with it. Every frame consumer is
       lock-stepped with the simulator: the same seed gives the same run on any machine. -->
  <arg name="route" default="$(dirname)/../worlds/routes/fig2_townhall_to_railway.ril"
       doc="route file, RIL or controlled English"/>
  <arg name="world" default="$(dirname)/../worlds/miniature_city.world"/>
  <arg name="seed" default="1" doc="the simulation's seed: its solver and every sensor's noise"/>
  <arg name="sensors" default="" doc="sim_node's sensor parameters over their defaults (sim.launch)"/>
  <arg name="lock_step" default="true" doc="true: the simulation waits at every frame for each consumer's answer (the same run on any machine); false: it runs at rtf and never waits, each perception node takes the newest frame and drops what it cannot process"/>
  <arg name="rtf" default="0" doc="real-time factor of the simulation; 0: as fast as it goes (lock-step), real time (free-running)"/>
  <arg name="overlap" default="true" doc="lock-step: the simulator steps on while the consumers work on a frame; what they answer takes effect at the next frame (sim_node's ~lock_step_overlap; deterministic as without, one frame of latency); false: the simulation waits at each frame with its physics too"/>
  <arg name="record" default="false" doc="record the run to output_dir/run.bag"/>
  <arg name="output_dir" default="$(dirname)/../output/demo" doc="where the report goes"/>
  <!-- The Fig. 2 start (CITY.md): street x=0 between I(0,0) and I(0,1), heading north. -->
  <arg name="start_x" default="0.0"/>
  <arg name="start_y" default="1.0"/>
  <arg name="start_yaw" default="1.570796"/>
  <arg name="output" default="log" doc="screen: every node's log on the console"/>
  <arg name="end_with_report" default="true" doc="the launch ends when the report is written"/>
  <arg name="send_route" default="true" doc="ril_follow sends the route; false: another client does"/>
  <arg name="respawn" default="true"
       doc="true: the obstacle map, anchoring, the footstep planner and the follower respawned (after 1 s) when they die (a respawned follower resumes the route: tests/faults_*.test; one that dies at start-up is not waited for after the simulator's startup_timeout, and the route fails without it); false: required, a death ends the run at once"/>
  <arg name="footsteps" default="$(find footstep_planner)/config/footsteps_humanoid.yaml"
       doc="the footstep planner's footstep set and options"/>

  <include file="$(find ode_humanoid_sim)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="sensors" value="$(arg sensors)"/>
    <!-- a dead simulator ends the route with "simulator lost" and its report, not the launch -->
    <arg name="required" value="false"/>
    <arg name="real_time_factor" value="$(eval arg('rtf') if arg('lock_step') or float(arg('rtf')) > 0 else 1.0)"/>
    <arg name="lock_step_overlap" value="$(arg overlap)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <!-- every consumer up before the first frame; feet set down at their planned heading -->
    <arg name="startup_settle" value="1.0"/>
    <arg name="heading_gain" value="1.0"/>
    <arg name="lock_step_topics" value="$(eval '[/anchoring/frame_ack, /obstacle_map/frame_ack, /footstep_planner/frame_ack, /route_follower/frame_ack]' if arg('lock_step') else '[]')"/>
  </include>
  <group ns="ril">
    <node pkg="ril_interpreter" type="ril_interpreter_node" name="interpreter" output="$(arg output)" required="true"/>
  </group>
  <include file="$(find landmark_anchoring)/launch/anchoring.launch">
    <arg name="respawn" value="$(arg respawn)"/>
    <!-- the camera at each frame's exact pose: the same anchors in every run (waiting for its
         transforms however loaded the machine is) -->
    <arg name="reproducible" value="$(arg lock_step)"/>
    <arg name="tf_timeout" value="$(eval 5.0 if arg('lock_step') else 0.5)"/>
    <arg name="queue_size" value="$(eval 100 if arg('lock_step') else 1)"/>
    <!-- the route the follower follows, as it hands it on -->
    <arg name="route_topic" value="/route_follower/route"/>
    <arg name="map_topic" value="/route_follower/topological_map"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <include file="$(find obstacle_map)/launch/obstacle_map.launch">
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="grid_every_frame" value="true"/>
    <arg name="occupancy_threshold" value="0.8"/>
    <arg name="tf_timeout" value="$(eval 5.0 if arg('lock_step') else 0.5)"/>
    <arg name="queue_size" value="$(eval 10 if arg('lock_step') else 1)"/>
    <!-- a quarter of the points: 13 mm apart at 2 m, finer than the 2 cm voxels, and the
         insertion (which sets the run's pace) four times as fast -->
    <arg name="stride" value="2"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <include file="$(find footstep_planner)/launch/footstep_planner.launch">
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="footsteps" value="$(arg footsteps)"/>
    <arg name="failure_dir" value="$(arg output_dir)"/>
    <!-- lock-step: bounded by expansions alone, no wall-clock limit (time_budget 0, for the
         stand-ins' plans and the expansion retry too): the same plans on any machine, however
         loaded; free-running: the set's own second of wall time too (the expansions bound a
         plan first on this machine, the retry's included), as the robot walks on meanwhile -->
    <arg name="max_expansions" value="30000"/>
    <arg name="time_budget" value="$(eval 0 if arg('lock_step') else 1.0)"/>
    <arg name="lock_step" value="$(arg lock_step)"/>
    <arg name="wait_for_map" value="$(arg lock_step)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <include file="$(find route_follower)/launch/route_follower.launch">
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="lock_step" value="$(arg lock_step)"/>
    <arg name="wait_for_map" value="$(arg lock_step)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <!-- ril_follow sends the route once route_report listens (a refused route's result comes at
       once) and ends after it; both are required, so a client that dies ends the run at once -->
  <node if="$(arg send_route)" pkg="route_follower" type="ril_follow" name="ril_follow" output="screen"
        required="$(arg end_with_report)"
        args="$(arg route) --result-json $(arg output_dir)/result.json --wait-for route_report"/>
  <node pkg="route_evaluation" type="route_report" name="route_report" output="$(arg output)"
        required="$(arg end_with_report)">
    <param name="world_file" value="$(arg world)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
  </node>
  <node if="$(arg record)" pkg="route_evaluation" type="record_run" name="record"
        args="$(arg output_dir)/run.bag /clock /tf /tf_static /odom /ground_truth/pose /joint_states
              /walking_status /executed_steps /stereo/left/image_raw /stereo/left/camera_info
              /stereo/right/image_raw /stereo/right/camera_info /route_follower/route
              /route_follower/topological_map /anchoring/anchors /obstacle_grid /ground_markings /footstep_planner/status
              /footstep_planner/plan /follow_route/goal /follow_route/feedback /follow_route/result"/>
</launch>
