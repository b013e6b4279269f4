"""footstep_planner Python module: the city read from the world file (city_world) and the run
report (report), ROS-free; the running graph as the master knows it (ros_graph)."""
