cmake_minimum_required(VERSION 3.10)
project(footstep_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS roscpp geometry_msgs nav_msgs sensor_msgs std_srvs tf2_ros ril_msgs ode_humanoid_sim)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(yaml-cpp REQUIRED)
find_package(ompl REQUIRED)
find_package(octomap REQUIRED)

catkin_package(INCLUDE_DIRS include
  LIBRARIES footstep_planner_maps footstep_planner footstep_planner_obstacles
  CATKIN_DEPENDS ${ROS_COMPONENTS})

# The walking controller's step library (ROS-free) from ode_humanoid_sim: its target when built
# in this workspace.
if(TARGET ode_humanoid_sim_walking)
  set(STEP_LIBRARY ode_humanoid_sim_walking)
else()
  set(STEP_LIBRARY ${ode_humanoid_sim_LIBRARIES})
endif()
set(STEP_LIMITS ${CMAKE_CURRENT_SOURCE_DIR}/../ode_humanoid_sim/config/step_limits.yaml)

# ---- ROS-free core: 2-D maps (occupancy grid, map_server files, distance map) ----
add_library(footstep_planner_maps src/grid_map.cpp src/test_maps.cpp)
target_include_directories(footstep_planner_maps PUBLIC include ${ode_humanoid_sim_INCLUDE_DIRS}
  ${OpenCV_INCLUDE_DIRS})
target_link_libraries(footstep_planner_maps ${OpenCV_LIBS} yaml-cpp)

# ---- ROS-free core: footstep set, collision check, body path (OMPL), anytime footstep search ----
add_library(footstep_planner src/footstep_set.cpp src/collision.cpp src/body_path.cpp src/footstep_search.cpp)
target_include_directories(footstep_planner PUBLIC include ${ode_humanoid_sim_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
target_link_libraries(footstep_planner footstep_planner_maps ${STEP_LIBRARY} ${OMPL_LIBRARIES} yaml-cpp)

# ---- ROS-free core: obstacle model (stereo points, OctoMap, projection to a grid) ----

# ---- ROS interface and nodes ----

# ---- Tools ----
add_executable(make_test_maps src/tools/make_test_maps.cpp)
target_link_libraries(make_test_maps footstep_planner_maps)

install(DIRECTORY include/footstep_planner/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # ---- tests: maps ----
  catkin_add_gtest(test_grid_map test/test_grid_map.cpp)
  target_link_libraries(test_grid_map footstep_planner_maps gtest_main)

  # ---- tests: search ----
  catkin_add_gtest(test_footstep_set test/test_footstep_set.cpp)
  target_link_libraries(test_footstep_set footstep_planner gtest_main)
  target_compile_definitions(test_footstep_set PRIVATE STEP_LIMITS="${STEP_LIMITS}"
    CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  catkin_add_gtest(test_footstep_search test/test_footstep_search.cpp)
  target_link_libraries(test_footstep_search footstep_planner gtest_main)
  target_compile_definitions(test_footstep_search PRIVATE STEP_LIMITS="${STEP_LIMITS}"
    CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")

  # ---- tests: obstacle model ----

  # ---- tests: ROS ----
endif()
