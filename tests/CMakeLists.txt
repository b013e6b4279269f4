cmake_minimum_required(VERSION 3.10)
project(ril_system_tests)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(interpreter_node.test)
  add_rostest(sim_node.test)
  add_rostest(sim_stereo_depth.test)
  add_rostest(sim_walking.test)
  add_rostest(sketch_page.test ARGS artifact_dir:=${CATKIN_TEST_RESULTS_DIR}/ril_system_tests/sketch_page)
endif()
