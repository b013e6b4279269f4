cmake_minimum_required(VERSION 3.10)
project(footstep_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS roscpp geometry_msgs nav_msgs sensor_msgs std_srvs tf2 tf2_ros message_filters actionlib actionlib_msgs
  ril_msgs ode_humanoid_sim)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
# The Python module (src/footstep_planner: city_world, report) for the report node and the tests.
catkin_python_setup()
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
# Map images and the tools' PNGs: libpng, not OpenCV's imgcodecs (image_io.h says why).
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(ompl REQUIRED)
find_package(octomap REQUIRED)

catkin_package(INCLUDE_DIRS include
  LIBRARIES footstep_planner_maps footstep_planner footstep_planner_obstacles footstep_planner_navigation footstep_planner_ros
  CATKIN_DEPENDS ${ROS_COMPONENTS})

# The footstep types and step limits (ROS-free) of ode_humanoid_sim, without the simulator and the
# walking controller: its target when built in this workspace.
# Likewise its lock-step consumer side for the ROS nodes.
if(TARGET ode_humanoid_sim_footsteps)
  set(STEP_LIBRARY ode_humanoid_sim_footsteps)
  set(LOCK_STEP_LIBRARY ode_humanoid_sim_lock_step)
else()
  set(STEP_LIBRARY ${ode_humanoid_sim_LIBRARIES})
  set(LOCK_STEP_LIBRARY ${ode_humanoid_sim_LIBRARIES})
endif()
set(STEP_LIMITS ${CMAKE_CURRENT_SOURCE_DIR}/../ode_humanoid_sim/config/step_limits.yaml)
set(CITY_WORLD ${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world)

# ---- ROS-free core: 2-D maps (occupancy grid, map_server files, distance map) ----
add_library(footstep_planner_maps src/grid_map.cpp src/image_io.cpp src/test_maps.cpp)
target_include_directories(footstep_planner_maps PUBLIC include ${ode_humanoid_sim_INCLUDE_DIRS}
  ${OpenCV_INCLUDE_DIRS})
target_link_libraries(footstep_planner_maps opencv_core opencv_imgproc PNG::PNG yaml-cpp)

# ---- ROS-free core: footstep set, collision check, body path (OMPL), anytime footstep search ----
# The search: its ARA* loop (footstep_search.cpp), heuristic (footstep_heuristic.cpp) and state
# table (state_table.cpp); their private headers stay in src/, not installed.
add_library(footstep_planner src/footstep_set.cpp src/collision.cpp src/body_path.cpp src/footstep_search.cpp
            src/footstep_heuristic.cpp src/state_table.cpp src/plan_refinement.cpp)
target_include_directories(footstep_planner PUBLIC include ${ode_humanoid_sim_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
target_link_libraries(footstep_planner footstep_planner_maps ${STEP_LIBRARY} ${OMPL_LIBRARIES} yaml-cpp)

# ---- ROS-free core: obstacle model (stereo points, OctoMap, projection to a grid) ----
# Needs only grid_map.h's inline OccupancyGrid (not footstep_planner_maps).
add_library(footstep_planner_obstacles src/stereo_points.cpp src/obstacle_map.cpp src/ground_markings.cpp)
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

# ---- ROS-free core: plan execution, the planning canvas, route following (action anchoring) ----
add_library(footstep_planner_navigation src/plan_execution.cpp src/planning_map.cpp src/route_follower.cpp)
target_include_directories(footstep_planner_navigation PUBLIC include ${ode_humanoid_sim_INCLUDE_DIRS})
target_link_libraries(footstep_planner_navigation footstep_planner_maps ${STEP_LIBRARY})

# ---- ROS interface and nodes ----
# obstacle_map_node: stereo -> OctoMap -> obstacle grid (ROS layer in obstacle_map_ros.cpp).
add_library(footstep_planner_obstacles_ros src/obstacle_map_ros.cpp)
target_include_directories(footstep_planner_obstacles_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(footstep_planner_obstacles_ros footstep_planner_obstacles ${LOCK_STEP_LIBRARY} ${catkin_LIBRARIES})
add_dependencies(footstep_planner_obstacles_ros ${catkin_EXPORTED_TARGETS})
add_executable(obstacle_map_node src/nodes/obstacle_map_node.cpp)
target_link_libraries(obstacle_map_node footstep_planner_obstacles_ros)
add_library(footstep_planner_ros src/footstep_planner_ros.cpp src/route_follower_ros.cpp)
target_include_directories(footstep_planner_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(footstep_planner_ros footstep_planner footstep_planner_navigation ${LOCK_STEP_LIBRARY} ${catkin_LIBRARIES})
add_dependencies(footstep_planner_ros ${catkin_EXPORTED_TARGETS})
add_executable(footstep_planner_node src/nodes/footstep_planner_node.cpp)
target_link_libraries(footstep_planner_node footstep_planner_ros)
add_executable(route_follower_node src/nodes/route_follower_node.cpp)
target_link_libraries(route_follower_node footstep_planner_ros)
catkin_install_python(PROGRAMS scripts/ril_follow DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/route_report DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS footstep_planner_maps footstep_planner footstep_planner_navigation footstep_planner_ros
  footstep_planner_node route_follower_node footstep_planner_obstacles footstep_planner_obstacles_ros obstacle_map_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- Tools ----
add_executable(make_test_maps src/tools/make_test_maps.cpp)
target_link_libraries(make_test_maps footstep_planner_maps)
find_package(nlohmann_json 3 REQUIRED)
add_executable(plan_footsteps src/tools/plan_footsteps.cpp)
target_link_libraries(plan_footsteps footstep_planner nlohmann_json::nlohmann_json)
# The default footstep set: the ASIMO-like one of humanoid_navigation (the benchmark's).
target_compile_definitions(plan_footsteps PRIVATE
  FOOTSTEP_DEFAULT_SET="${CMAKE_CURRENT_SOURCE_DIR}/config/footsteps_asimo.yaml")

install(DIRECTORY include/footstep_planner/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # ---- tests: maps ----
  catkin_add_gtest(test_grid_map test/test_grid_map.cpp)
  target_link_libraries(test_grid_map footstep_planner_maps gtest_main)
  catkin_add_gtest(test_image_io test/test_image_io.cpp)
  target_link_libraries(test_image_io footstep_planner_maps gtest_main)

  # ---- tests: search ----
  catkin_add_gtest(test_footstep_set test/test_footstep_set.cpp)
  target_link_libraries(test_footstep_set footstep_planner gtest_main)
  target_compile_definitions(test_footstep_set PRIVATE STEP_LIMITS="${STEP_LIMITS}"
    CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  catkin_add_gtest(test_footstep_heuristic test/test_footstep_heuristic.cpp)
  target_link_libraries(test_footstep_heuristic footstep_planner gtest_main)
  target_compile_definitions(test_footstep_heuristic PRIVATE CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  catkin_add_gtest(test_footstep_search test/test_footstep_search.cpp)
  target_link_libraries(test_footstep_search footstep_planner footstep_planner_navigation gtest_main)
  target_compile_definitions(test_footstep_search PRIVATE STEP_LIMITS="${STEP_LIMITS}"
    CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")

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
  # Plan execution and canvas (core).
  catkin_add_gtest(test_plan_execution test/test_plan_execution.cpp)
  target_link_libraries(test_plan_execution footstep_planner_navigation gtest_main)
  # The follower on routes the interpreter reads, through the ril_msgs the node gets.
  if(TARGET ril_interpreter_ros)
    set(RIL_INTERPRETER_ROS ril_interpreter_ros)
  else()
    find_package(ril_interpreter REQUIRED)
    set(RIL_INTERPRETER_ROS ${ril_interpreter_LIBRARIES})
    include_directories(${ril_interpreter_INCLUDE_DIRS})
  endif()
  set(RIL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
  catkin_add_gtest(test_route_follower test/test_route_follower.cpp)
  target_link_libraries(test_route_follower footstep_planner_ros ${RIL_INTERPRETER_ROS} gtest_main)
  target_compile_definitions(test_route_follower PRIVATE
    RIL_LEXICON="${CMAKE_CURRENT_SOURCE_DIR}/../ril_interpreter/config/lexicon.yaml"
    FIG2_RIL="${RIL_ROOT}/tests/data/golden/fig2_townhall_to_railway.ril"
    EXPERIMENT1_RIL="${RIL_ROOT}/tests/data/sketches/experiment1_station_to_mcdonalds.ril"
    TOWNHALL_TO_SATURN_RIL="${RIL_ROOT}/tests/data/routes/townhall_to_saturn.ril")
endif()
