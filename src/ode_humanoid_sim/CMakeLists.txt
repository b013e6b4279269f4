cmake_minimum_required(VERSION 3.10)
project(ode_humanoid_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS roscpp roslib image_transport tf2_ros tf2_eigen sensor_msgs geometry_msgs
  nav_msgs rosgraph_msgs std_srvs ril_msgs ril_common state_estimation)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED ode)

catkin_package(INCLUDE_DIRS include LIBRARIES ode_humanoid_sim_model ode_humanoid_sim ode_humanoid_sim_world ode_humanoid_sim_walking
  ode_humanoid_sim_render
  CATKIN_DEPENDS ${ROS_COMPONENTS})

# ROS-free core: the robot model (URDF, forward kinematics), which the robot's own software uses
# too; no physics.
add_library(ode_humanoid_sim_model
  src/sim/robot_model.cpp
)
target_include_directories(ode_humanoid_sim_model PUBLIC include ${EIGEN3_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ode_humanoid_sim_model PUBLIC ril_common ${urdfdom_LIBRARIES})

# ROS-free core: physics, sensors, the simulation loop (its odometry: state_estimation).
add_library(ode_humanoid_sim
  src/sim/physics.cpp
  src/sim/imu.cpp
  src/sim/joint_sensors.cpp
  src/sim/simulator.cpp
)
target_include_directories(ode_humanoid_sim PUBLIC include ${EIGEN3_INCLUDE_DIR} ${ODE_INCLUDE_DIRS})
target_link_libraries(ode_humanoid_sim PUBLIC ode_humanoid_sim_model state_estimation ${ODE_LIBRARIES} assimp::assimp)
target_compile_options(ode_humanoid_sim PUBLIC ${ODE_CFLAGS_OTHER})

install(TARGETS ode_humanoid_sim_model ode_humanoid_sim
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# ROS-free core: the SDF world (libsdformat 12): scene boxes, static boxes, city metadata.
find_package(sdformat12 REQUIRED)
add_library(ode_humanoid_sim_world
  src/world/world_model.cpp
)
target_include_directories(ode_humanoid_sim_world PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(ode_humanoid_sim_world PUBLIC ode_humanoid_sim PRIVATE sdformat12::sdformat12)
install(TARGETS ode_humanoid_sim_world
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

find_package(yaml-cpp REQUIRED)

# ROS-free core: the walking controller (leg IK, ZMP preview control, state machine): the
# robot's model and its senses (walking_sensors.h), not the simulator.
add_library(ode_humanoid_sim_walking
  src/walking/leg_ik.cpp
  src/walking/preview_control.cpp
  src/walking/walking_controller.cpp
)
target_link_libraries(ode_humanoid_sim_walking ode_humanoid_sim_model yaml-cpp)
install(TARGETS ode_humanoid_sim_walking
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# ROS-free core: offscreen stereo rendering of the scene (OSMesa, no X, no GPU).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
pkg_check_modules(OSMESA REQUIRED osmesa)
add_library(ode_humanoid_sim_render
  src/render/renderer.cpp
  src/render/camera_effects.cpp
)
target_include_directories(ode_humanoid_sim_render PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_include_directories(ode_humanoid_sim_render PRIVATE ${OpenCV_INCLUDE_DIRS}
  ${OSMESA_INCLUDE_DIRS})
target_link_libraries(ode_humanoid_sim_render PRIVATE opencv_core opencv_imgproc
  opencv_imgcodecs ${OSMESA_LIBRARIES})
install(TARGETS ode_humanoid_sim_render
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ode_humanoid_sim/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ROS interface (parameters, topics, tf, services) and the node.
add_library(ode_humanoid_sim_ros src/ros/sim_ros.cpp src/ros/msg_conversion.cpp)
target_include_directories(ode_humanoid_sim_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(ode_humanoid_sim_ros ode_humanoid_sim ode_humanoid_sim_world ode_humanoid_sim_render
  ode_humanoid_sim_walking ril_common_ros ${catkin_LIBRARIES})
add_dependencies(ode_humanoid_sim_ros ${catkin_EXPORTED_TARGETS})
add_executable(sim_node src/nodes/sim_node.cpp)
target_link_libraries(sim_node ode_humanoid_sim_ros)
# Headless pictures of a world: stereo pair and top-down map (no ROS).
add_executable(sim_snapshot src/tools/sim_snapshot.cpp)
target_include_directories(sim_snapshot PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(sim_snapshot ode_humanoid_sim ode_humanoid_sim_world ode_humanoid_sim_render
  opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(sim_snapshot PRIVATE ODE_HUMANOID_SIM_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(TARGETS ode_humanoid_sim_ros sim_node sim_snapshot
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(ode_humanoid_sim_test
    test/test_robot_model.cpp
    test/test_physics.cpp
    test/test_simulator.cpp
    test/test_imu.cpp
    test/test_joint_sensors.cpp
  )
  target_link_libraries(ode_humanoid_sim_test ode_humanoid_sim gtest_main)
  target_compile_definitions(ode_humanoid_sim_test PRIVATE
    HUMANOID_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/humanoid.urdf"
    TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")

  catkin_add_gtest(world_render_test test/test_world_render.cpp)
  target_include_directories(world_render_test PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(world_render_test ode_humanoid_sim_world ode_humanoid_sim_render
    opencv_core opencv_imgproc opencv_imgcodecs gtest_main)
  target_compile_definitions(world_render_test PRIVATE
    CITY_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world")

  catkin_add_gtest(world_test
    test/test_world_model.cpp
  )
  target_link_libraries(world_test ode_humanoid_sim_world gtest_main)
  target_compile_definitions(world_test PRIVATE
    CITY_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world"
    WORLD_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data/worlds")

  catkin_add_gtest(walking_test
    test/test_leg_ik.cpp
    test/test_preview_control.cpp
    test/test_walking.cpp
    TIMEOUT 300
  )
  target_link_libraries(walking_test ode_humanoid_sim_walking ode_humanoid_sim gtest_main)
  target_compile_definitions(walking_test PRIVATE
    HUMANOID_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/humanoid.urdf"
    TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")

  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
  catkin_add_gtest(render_test
    test/test_renderer.cpp
    test/test_camera_effects.cpp
  )
  target_include_directories(render_test PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(render_test ode_humanoid_sim_render opencv_core opencv_imgproc
    opencv_imgcodecs opencv_calib3d gtest_main)
endif()

# Renderer timing (not a test): devel/lib/ode_humanoid_sim/render_bench
add_executable(render_bench bench/render_bench.cpp)
target_include_directories(render_bench PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(render_bench ode_humanoid_sim_render opencv_core opencv_imgproc
  opencv_imgcodecs)

# Simulator timing (not a test; issue 3): devel/lib/ode_humanoid_sim/sim_bench
add_executable(sim_bench bench/sim_bench.cpp)
target_include_directories(sim_bench PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(sim_bench ode_humanoid_sim ode_humanoid_sim_world ode_humanoid_sim_render
  ${OSMESA_LIBRARIES})
target_compile_definitions(sim_bench PRIVATE
  HUMANOID_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/humanoid.urdf"
  CITY_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world")

# Walking robustness (not a test): devel/lib/ode_humanoid_sim/walk_robustness_bench
add_executable(walk_robustness_bench bench/walk_robustness_bench.cpp)
target_include_directories(walk_robustness_bench PRIVATE test)
target_link_libraries(walk_robustness_bench ode_humanoid_sim ode_humanoid_sim_walking)
target_compile_definitions(walk_robustness_bench PRIVATE
  HUMANOID_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/humanoid.urdf"
  STEP_LIMITS="${CMAKE_CURRENT_SOURCE_DIR}/config/step_limits.yaml")

# Odometry drift (not a test; issue 18): devel/lib/ode_humanoid_sim/odometry_bench
add_executable(odometry_bench bench/odometry_bench.cpp)
target_include_directories(odometry_bench PRIVATE test)
target_link_libraries(odometry_bench ode_humanoid_sim ode_humanoid_sim_walking)
target_compile_definitions(odometry_bench PRIVATE
  HUMANOID_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/humanoid.urdf"
  STEP_LIMITS="${CMAKE_CURRENT_SOURCE_DIR}/config/step_limits.yaml")

# Walking timing (not a test; issue 4): devel/lib/ode_humanoid_sim/walk_bench
add_executable(walk_bench bench/walk_bench.cpp)
target_link_libraries(walk_bench ode_humanoid_sim ode_humanoid_sim_walking ode_humanoid_sim_world
  ode_humanoid_sim_render)
target_compile_definitions(walk_bench PRIVATE
  HUMANOID_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/humanoid.urdf"
  CITY_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world"
  STEP_LIMITS="${CMAKE_CURRENT_SOURCE_DIR}/config/step_limits.yaml")
