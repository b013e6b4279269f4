"""route_follower Python module: the running ROS graph as the master knows it (ros_graph), for ril_follow and the run tests."""
