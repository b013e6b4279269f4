cmake_minimum_required(VERSION 3.10)
project(route_evaluation)

# The evaluation of a route-following run: the world read for the judges and the report (the
# simulator's truth: never on the robot's side), and route_report. Python only.
find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/route_report DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/record_run DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
