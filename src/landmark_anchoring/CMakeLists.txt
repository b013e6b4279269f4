cmake_minimum_required(VERSION 3.10)
project(landmark_anchoring)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS roscpp roslib sensor_msgs geometry_msgs message_filters tf2_ros tf2_msgs ril_msgs
  ril_interpreter ril_common)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d flann)

catkin_package(INCLUDE_DIRS include LIBRARIES landmark_anchoring landmark_anchoring_ros CATKIN_DEPENDS ${ROS_COMPONENTS})

set(ANCHORING_MODELS ${CMAKE_CURRENT_SOURCE_DIR}/models)
set(RIL_LEXICON ${ril_interpreter_SOURCE_PREFIX}/config/lexicon.yaml)

# ROS-free core: appearance models, stereo localisation, recognition, conceptual space,
# anchoring. recognition.cpp runs one recogniser per feature class (src/core/recognition/, whose
# header is private to the library).
add_library(landmark_anchoring
  src/core/appearance.cpp
  src/core/stereo.cpp
  src/core/conceptual_space.cpp
  src/core/recognition.cpp
  src/core/recognition/context.cpp
  src/core/recognition/symbol_recogniser.cpp
  src/core/recognition/color_recogniser.cpp
  src/core/recognition/shape_recogniser.cpp
  src/core/recognition/texture_recogniser.cpp
  src/core/lexicon_models.cpp
  src/core/anchoring.cpp
)
target_include_directories(landmark_anchoring PUBLIC include ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
# The interpreter's ROS-free lexicon (its library target when built in this workspace).
if(TARGET ril_interpreter)
  set(RIL_INTERPRETER_CORE ril_interpreter)
else()
  set(RIL_INTERPRETER_CORE ${ril_interpreter_LIBRARIES})
endif()
target_include_directories(landmark_anchoring PRIVATE ${ril_interpreter_INCLUDE_DIRS})
target_link_libraries(landmark_anchoring PUBLIC ril_common opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d
  opencv_calib3d opencv_flann PRIVATE ${RIL_INTERPRETER_CORE})

# ROS interface (parameters, topics, tf, lock-step, the query service) and the node.
add_library(landmark_anchoring_ros src/ros/anchoring_ros.cpp src/ros/msg_conversion.cpp)
target_include_directories(landmark_anchoring_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(landmark_anchoring_ros landmark_anchoring ril_common_ros ${catkin_LIBRARIES})
add_dependencies(landmark_anchoring_ros ${catkin_EXPORTED_TARGETS})
add_executable(anchoring_node src/nodes/anchoring_node.cpp)
target_link_libraries(anchoring_node landmark_anchoring_ros)

install(TARGETS landmark_anchoring landmark_anchoring_ros anchoring_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/landmark_anchoring/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  set(CITY_WORLD ${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world)
  # Unit tests without the simulator.
  catkin_add_gtest(anchoring_core_test
    test/test_appearance.cpp
    test/test_components.cpp
    test/test_stereo.cpp
  )
  target_link_libraries(anchoring_core_test landmark_anchoring gtest_main)
  target_compile_definitions(anchoring_core_test PRIVATE ANCHORING_MODELS="${ANCHORING_MODELS}"
    RIL_LEXICON="${RIL_LEXICON}")

  # On images the simulator's renderer makes of the city (ode_humanoid_sim).
  catkin_add_gtest(anchoring_recognition_test test/test_recognition.cpp TIMEOUT 600)
  target_link_libraries(anchoring_recognition_test landmark_anchoring ode_humanoid_sim_world
    ode_humanoid_sim_render gtest_main)
  target_compile_definitions(anchoring_recognition_test PRIVATE ANCHORING_MODELS="${ANCHORING_MODELS}"
    CITY_WORLD="${CITY_WORLD}" RIL_LEXICON="${RIL_LEXICON}")

  # The same under Mesa's other software rasteriser: llvmpipe JITs for the host CPU, and
  # softpipe's images differ from it at edges as another CPU's do (the margin of the bars).
  catkin_add_gtest(anchoring_recognition_softpipe_test test/test_recognition.cpp TIMEOUT 600)
  target_link_libraries(anchoring_recognition_softpipe_test landmark_anchoring ode_humanoid_sim_world
    ode_humanoid_sim_render gtest_main)
  target_compile_definitions(anchoring_recognition_softpipe_test PRIVATE ANCHORING_MODELS="${ANCHORING_MODELS}"
    CITY_WORLD="${CITY_WORLD}" RIL_LEXICON="${RIL_LEXICON}" GALLIUM_DRIVER="softpipe")

  catkin_add_gtest(anchoring_test test/test_anchoring.cpp TIMEOUT 600)
  target_link_libraries(anchoring_test landmark_anchoring ode_humanoid_sim_world ode_humanoid_sim_render gtest_main)
  target_compile_definitions(anchoring_test PRIVATE ANCHORING_MODELS="${ANCHORING_MODELS}"
    CITY_WORLD="${CITY_WORLD}" RIL_LEXICON="${RIL_LEXICON}")

  # Debugging aid (not a test): renders a viewpoint, prints and draws its percepts.
  add_executable(anchoring_view_tool test/view_tool.cpp)
  target_link_libraries(anchoring_view_tool landmark_anchoring ode_humanoid_sim_world ode_humanoid_sim_render)
  target_compile_definitions(anchoring_view_tool PRIVATE ANCHORING_MODELS="${ANCHORING_MODELS}"
    CITY_WORLD="${CITY_WORLD}" RIL_LEXICON="${RIL_LEXICON}")
endif()

# Per-frame timing (not a test; docs/benchmarks.md): devel/lib/landmark_anchoring/anchoring_bench
if(TARGET ode_humanoid_sim_render)
  add_executable(anchoring_bench bench/anchoring_bench.cpp)
  target_link_libraries(anchoring_bench landmark_anchoring ode_humanoid_sim_world ode_humanoid_sim_render)
  target_compile_definitions(anchoring_bench PRIVATE ANCHORING_MODELS="${ANCHORING_MODELS}"
    CITY_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world" RIL_LEXICON="${RIL_LEXICON}")
endif()
