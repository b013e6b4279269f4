cmake_minimum_required(VERSION 3.10)
project(state_estimation)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)

catkin_package(INCLUDE_DIRS include ${EIGEN3_INCLUDE_DIR} LIBRARIES state_estimation)

# ---- ROS-free core: the robot's state from its own sensors (issue 18) ----
add_library(state_estimation src/core/attitude_filter.cpp src/core/leg_odometry.cpp src/core/state_estimator.cpp)
target_include_directories(state_estimation PUBLIC include ${EIGEN3_INCLUDE_DIR})
install(TARGETS state_estimation
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/state_estimation/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(state_estimation_test test/test_attitude_filter.cpp test/test_leg_odometry.cpp
  test/test_state_estimator.cpp)
  target_link_libraries(state_estimation_test state_estimation gtest_main)
endif()
