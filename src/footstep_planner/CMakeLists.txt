cmake_minimum_required(VERSION 3.10)
project(footstep_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS roscpp roslib geometry_msgs nav_msgs sensor_msgs std_srvs tf2 tf2_ros tf2_geometry_msgs ril_msgs
  ril_common)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(yaml-cpp REQUIRED)
find_package(ompl REQUIRED)

catkin_package(INCLUDE_DIRS include
  LIBRARIES footstep_planner footstep_planner_ros
  CATKIN_DEPENDS ${ROS_COMPONENTS})


# ---- ROS-free core: footstep set, collision check, body path (OMPL), anytime footstep search,
# plan execution, the planning canvas, the benchmark's test maps ----
add_library(footstep_planner src/core/footstep_set.cpp src/core/collision.cpp src/core/body_path.cpp
  src/core/footstep_search.cpp src/core/footstep_heuristic.cpp src/core/state_table.cpp
  src/core/plan_refinement.cpp src/core/plan_execution.cpp src/core/planning_map.cpp src/core/test_maps.cpp)
target_include_directories(footstep_planner PUBLIC include ${OMPL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(footstep_planner PUBLIC ril_common ril_common_maps ${OMPL_LIBRARIES} yaml-cpp)

# ---- ROS interface and node ----
add_library(footstep_planner_ros src/ros/footstep_planner_ros.cpp)
target_include_directories(footstep_planner_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(footstep_planner_ros footstep_planner ril_common_ros ${catkin_LIBRARIES})
add_dependencies(footstep_planner_ros ${catkin_EXPORTED_TARGETS})
add_executable(footstep_planner_node src/nodes/footstep_planner_node.cpp)
target_link_libraries(footstep_planner_node footstep_planner_ros)
install(TARGETS footstep_planner footstep_planner_ros footstep_planner_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- Tools ----
add_executable(make_test_maps src/tools/make_test_maps.cpp)
target_link_libraries(make_test_maps footstep_planner)
find_package(nlohmann_json 3 REQUIRED)
add_executable(plan_footsteps src/tools/plan_footsteps.cpp)
target_link_libraries(plan_footsteps footstep_planner nlohmann_json::nlohmann_json)
# The default footstep set: the ASIMO-like one of humanoid_navigation (the benchmark's).
target_compile_definitions(plan_footsteps PRIVATE
  FOOTSTEP_DEFAULT_SET="${CMAKE_CURRENT_SOURCE_DIR}/config/footsteps_asimo.yaml")
install(TARGETS make_test_maps plan_footsteps RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY include/footstep_planner/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The humanoid's step limits (the robot's file, not the planner's).
  find_package(ode_humanoid_sim REQUIRED)
  set(STEP_LIMITS ${ode_humanoid_sim_SOURCE_PREFIX}/config/step_limits.yaml)
  catkin_add_gtest(test_test_maps test/test_test_maps.cpp)
  target_link_libraries(test_test_maps footstep_planner gtest_main)
  catkin_add_gtest(test_footstep_set test/test_footstep_set.cpp)
  target_link_libraries(test_footstep_set footstep_planner gtest_main)
  target_compile_definitions(test_footstep_set PRIVATE STEP_LIMITS="${STEP_LIMITS}"
    CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  catkin_add_gtest(test_footstep_heuristic test/test_footstep_heuristic.cpp)
  target_link_libraries(test_footstep_heuristic footstep_planner gtest_main)
  target_compile_definitions(test_footstep_heuristic PRIVATE CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  catkin_add_gtest(test_footstep_search test/test_footstep_search.cpp)
  target_link_libraries(test_footstep_search footstep_planner gtest_main)
  target_compile_definitions(test_footstep_search PRIVATE STEP_LIMITS="${STEP_LIMITS}"
    CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  catkin_add_gtest(test_plan_execution test/test_plan_execution.cpp)
  target_link_libraries(test_plan_execution footstep_planner gtest_main)
endif()
