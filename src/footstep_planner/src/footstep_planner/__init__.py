"""footstep_planner Python module: the city read from the world file (city_world) and the run
report (report), ROS-free."""
