cmake_minimum_required(VERSION 3.10)
project(footstep_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS roscpp geometry_msgs nav_msgs sensor_msgs std_srvs tf2_ros message_filters ril_msgs ode_humanoid_sim)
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
set(CITY_WORLD ${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world)

# ---- ROS-free core: 2-D maps (occupancy grid, map_server files, distance map) ----

# ---- ROS-free core: footstep set, collision check, body path (OMPL), anytime footstep search ----

# ---- ROS-free core: obstacle model (stereo points, OctoMap, projection to a grid) ----
# Needs only grid_map.h's inline OccupancyGrid (not footstep_planner_maps).
add_library(footstep_planner_obstacles src/stereo_points.cpp src/obstacle_map.cpp)
target_include_directories(footstep_planner_obstacles PUBLIC include ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS}
  ${OCTOMAP_INCLUDE_DIRS} ${ode_humanoid_sim_INCLUDE_DIRS})
target_link_libraries(footstep_planner_obstacles PUBLIC ${OCTOMAP_LIBRARIES} opencv_core opencv_imgproc opencv_calib3d)
# Matcher quality and insertion rate on the simulator's rendering of the city (not a test;
# docs/benchmarks.md "OctoMap"): devel/lib/footstep_planner/obstacle_bench
if(TARGET ode_humanoid_sim_render)
  add_executable(obstacle_bench bench/obstacle_bench.cpp)
  target_include_directories(obstacle_bench PRIVATE ../landmark_anchoring/include ../landmark_anchoring/test)
  target_link_libraries(obstacle_bench footstep_planner_obstacles ode_humanoid_sim_world ode_humanoid_sim_render)
  target_compile_definitions(obstacle_bench PRIVATE CITY_WORLD="${CITY_WORLD}")
endif()

# ---- ROS interface and nodes ----
# obstacle_map_node: stereo -> OctoMap -> obstacle grid (ROS layer in obstacle_map_ros.cpp).
add_library(footstep_planner_obstacles_ros src/obstacle_map_ros.cpp)
target_include_directories(footstep_planner_obstacles_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(footstep_planner_obstacles_ros footstep_planner_obstacles ${catkin_LIBRARIES})
add_dependencies(footstep_planner_obstacles_ros ${catkin_EXPORTED_TARGETS})
add_executable(obstacle_map_node src/nodes/obstacle_map_node.cpp)
target_link_libraries(obstacle_map_node footstep_planner_obstacles_ros)
install(TARGETS footstep_planner_obstacles footstep_planner_obstacles_ros obstacle_map_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- Tools ----

install(DIRECTORY include/footstep_planner/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # ---- tests: maps ----

  # ---- tests: search ----

  # ---- tests: obstacle model ----
  catkin_add_gtest(obstacle_map_test test/test_obstacle_map.cpp)
  target_link_libraries(obstacle_map_test footstep_planner_obstacles gtest_main)
  # Stereo points on the simulator's rendering of the city, against its geometry (the
  # renderer and the ray-casting judge of landmark_anchoring's test views).
  if(TARGET ode_humanoid_sim_render)
    catkin_add_gtest(stereo_points_test test/test_stereo_points.cpp)
    target_include_directories(stereo_points_test PRIVATE ../landmark_anchoring/include ../landmark_anchoring/test)
    target_link_libraries(stereo_points_test footstep_planner_obstacles ode_humanoid_sim_world ode_humanoid_sim_render
      gtest_main)
    target_compile_definitions(stereo_points_test PRIVATE CITY_WORLD="${CITY_WORLD}")
  endif()

  # ---- tests: ROS ----
endif()
