"""route_evaluation Python module, ROS-free: the city read from the world file (city_world), for
the judges and the report, and the run report (report)."""
