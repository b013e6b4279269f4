cmake_minimum_required(VERSION 3.10)
project(route_follower)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS roscpp geometry_msgs nav_msgs sensor_msgs std_msgs std_srvs tf2 actionlib actionlib_msgs ril_msgs ril_common)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
# The Python module (src/route_follower: ros_graph) for ril_follow and the tests.
catkin_python_setup()

catkin_package(INCLUDE_DIRS include LIBRARIES route_follower route_follower_ros CATKIN_DEPENDS ${ROS_COMPONENTS})

# ---- ROS-free core: the paper's action anchoring (symbolic actions -> navigation goals) ----
find_package(nlohmann_json 3 REQUIRED)
add_library(route_follower src/core/route_follower.cpp src/core/progress.cpp)
target_include_directories(route_follower PUBLIC include)
target_link_libraries(route_follower PUBLIC ril_common ril_common_maps PRIVATE nlohmann_json::nlohmann_json)

# ---- ROS interface, node and client ----
add_library(route_follower_ros src/ros/route_follower_ros.cpp src/ros/msg_conversion.cpp)
target_include_directories(route_follower_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(route_follower_ros route_follower ril_common_ros ${catkin_LIBRARIES})
add_dependencies(route_follower_ros ${catkin_EXPORTED_TARGETS})
add_executable(route_follower_node src/nodes/route_follower_node.cpp)
target_link_libraries(route_follower_node route_follower_ros)
catkin_install_python(PROGRAMS scripts/ril_follow DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS route_follower route_follower_ros route_follower_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/route_follower/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The follower on routes the interpreter reads, through the ril_msgs the node gets.
  find_package(ril_interpreter REQUIRED)  # also its lexicon (ril_interpreter_SOURCE_PREFIX)
  if(TARGET ril_interpreter_ros)
    set(RIL_INTERPRETER_ROS ril_interpreter_ros)
  else()
    set(RIL_INTERPRETER_ROS ${ril_interpreter_LIBRARIES})
    include_directories(${ril_interpreter_INCLUDE_DIRS})
  endif()
  set(RIL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
  catkin_add_gtest(test_route_follower test/test_route_follower.cpp test/test_stamped_history.cpp)
  target_link_libraries(test_route_follower route_follower_ros ${RIL_INTERPRETER_ROS} gtest_main)
  target_compile_definitions(test_route_follower PRIVATE
    RIL_LEXICON="${ril_interpreter_SOURCE_PREFIX}/config/lexicon.yaml"
    FIG2_RIL="${RIL_ROOT}/tests/data/golden/fig2_townhall_to_railway.ril"
    EXPERIMENT1_RIL="${RIL_ROOT}/tests/data/sketches/experiment1_station_to_mcdonalds.ril"
    TOWNHALL_TO_SATURN_RIL="${RIL_ROOT}/tests/data/routes/townhall_to_saturn.ril")
endif()
