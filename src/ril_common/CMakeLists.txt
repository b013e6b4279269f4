cmake_minimum_required(VERSION 3.10)
project(ril_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS roscpp tf2 tf2_ros tf2_msgs tf2_eigen geometry_msgs nav_msgs sensor_msgs ril_msgs)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
# Map images: libpng, not OpenCV's imgcodecs (image_io.h says why).
find_package(PNG REQUIRED)

catkin_package(INCLUDE_DIRS include ${EIGEN3_INCLUDE_DIR}
  LIBRARIES ril_common ril_common_maps ril_common_ros
  CATKIN_DEPENDS ${ROS_COMPONENTS})

# ---- ROS-free core: poses, footsteps, step limits, input errors, the stereo camera model, frame drops ----
add_library(ril_common src/core/footsteps.cpp src/core/frame_drops.cpp)
target_include_directories(ril_common PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(ril_common PUBLIC yaml-cpp)

# ---- ROS-free core: 2-D maps (occupancy grid, map_server files, distance map) ----
add_library(ril_common_maps src/core/grid_map.cpp src/core/image_io.cpp)
target_include_directories(ril_common_maps PUBLIC include ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ril_common_maps PUBLIC opencv_core opencv_imgproc PNG::PNG yaml-cpp)

# ---- ROS layer: the lock-step and stereo consumers' side (their tf across time going back), the message conversions ----
add_library(ril_common_ros src/ros/lock_step_consumer.cpp src/ros/camera_consumer.cpp src/ros/msg_conversion.cpp
  src/ros/tf_jump_guard.cpp)
target_include_directories(ril_common_ros PUBLIC include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ril_common_ros PUBLIC ril_common ril_common_maps ${catkin_LIBRARIES} opencv_core
  opencv_imgproc)
add_dependencies(ril_common_ros ${catkin_EXPORTED_TARGETS})

install(TARGETS ril_common ril_common_maps ril_common_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ril_common/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(ril_common_test test/test_footsteps.cpp test/test_frame_drops.cpp)
  target_link_libraries(ril_common_test ril_common gtest_main)
  target_compile_definitions(ril_common_test PRIVATE TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")

  catkin_add_gtest(ril_common_maps_test test/test_grid_map.cpp test/test_image_io.cpp)
  target_link_libraries(ril_common_maps_test ril_common_maps gtest_main)

  catkin_add_gtest(ril_common_ros_test test/test_camera_consumer.cpp test/test_msg_conversion.cpp)
  target_link_libraries(ril_common_ros_test ril_common_ros gtest_main)
endif()
