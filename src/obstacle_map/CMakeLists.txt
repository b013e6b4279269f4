cmake_minimum_required(VERSION 3.10)
project(obstacle_map)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS roscpp nav_msgs sensor_msgs message_filters tf2_ros ril_msgs ril_common)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d video)
find_package(octomap REQUIRED)

catkin_package(INCLUDE_DIRS include LIBRARIES obstacle_map obstacle_map_ros CATKIN_DEPENDS ${ROS_COMPONENTS})

set(CITY_WORLD ${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world)
if(TARGET ode_humanoid_sim_render)
  find_package(landmark_anchoring REQUIRED)  # its test views (landmark_anchoring_SOURCE_PREFIX/test)
endif()

# ---- ROS-free core: stereo points (rows aligned online), the OctoMap and its projection to a grid,
# ground markings ----
add_library(obstacle_map src/core/stereo_points.cpp src/core/obstacle_map.cpp src/core/ground_markings.cpp
            src/core/viewpoint_gate.cpp src/core/row_alignment.cpp)
target_include_directories(obstacle_map PUBLIC include ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS}
  ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(obstacle_map PUBLIC ril_common ril_common_maps ${OCTOMAP_LIBRARIES} opencv_core
  opencv_imgproc opencv_calib3d opencv_video)

# ---- ROS interface and node: stereo -> OctoMap -> obstacle grid ----
add_library(obstacle_map_ros src/ros/obstacle_map_ros.cpp src/ros/msg_conversion.cpp)
target_include_directories(obstacle_map_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(obstacle_map_ros obstacle_map ril_common_ros ${catkin_LIBRARIES})
add_dependencies(obstacle_map_ros ${catkin_EXPORTED_TARGETS})
add_executable(obstacle_map_node src/nodes/obstacle_map_node.cpp)
target_link_libraries(obstacle_map_node obstacle_map_ros)
install(TARGETS obstacle_map obstacle_map_ros obstacle_map_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/obstacle_map/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Matcher quality and insertion rate on the simulator's rendering of the city (not a test;
# docs/benchmarks.md "OctoMap"): devel/lib/obstacle_map/obstacle_bench. The simulator's renderer
# and anchoring's test views are the judge here, as in the tests below.
if(TARGET ode_humanoid_sim_render)
  add_executable(obstacle_bench bench/obstacle_bench.cpp)
  target_include_directories(obstacle_bench PRIVATE ${landmark_anchoring_SOURCE_PREFIX}/include ${landmark_anchoring_SOURCE_PREFIX}/test)
  target_link_libraries(obstacle_bench obstacle_map ode_humanoid_sim_world ode_humanoid_sim_render)
  target_compile_definitions(obstacle_bench PRIVATE CITY_WORLD="${CITY_WORLD}")
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(obstacle_map_test test/test_obstacle_map.cpp test/test_viewpoint_gate.cpp)
  target_link_libraries(obstacle_map_test obstacle_map gtest_main)
  # Stereo points on the simulator's rendering of the city, against its geometry (the
  # renderer and the ray-casting judge of landmark_anchoring's test views).
  if(TARGET ode_humanoid_sim_render)
    catkin_add_gtest(stereo_points_test test/test_stereo_points.cpp test/test_row_alignment.cpp)
    target_include_directories(stereo_points_test PRIVATE ${landmark_anchoring_SOURCE_PREFIX}/include ${landmark_anchoring_SOURCE_PREFIX}/test)
    target_link_libraries(stereo_points_test obstacle_map ode_humanoid_sim_world ode_humanoid_sim_render gtest_main)
    target_compile_definitions(stereo_points_test PRIVATE CITY_WORLD="${CITY_WORLD}")
  endif()
endif()
