cmake_minimum_required(VERSION 3.10)
project(ril_interpreter)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp roslib std_msgs ril_msgs)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GVC REQUIRED libgvc libcgraph)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
pkg_check_modules(CAIRO REQUIRED cairo)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ril_interpreter ril_interpreter_render ril_interpreter_sketch_render
  CATKIN_DEPENDS roscpp std_msgs ril_msgs
)

set(RIL_LEXICON ${CMAKE_CURRENT_SOURCE_DIR}/config/lexicon.yaml)

# ROS-free core.
add_library(ril_interpreter
  src/core/types.cpp
  src/core/text.cpp
  src/core/lexicon.cpp
  src/core/ril_reader.cpp
  src/core/english_reader.cpp
  src/core/interpreter.cpp
  src/core/topological_map.cpp
  src/core/format.cpp
  src/core/sketch.cpp
  src/core/sketch_parser.cpp
  src/core/sketch_reasoner.cpp
  src/core/sketch_writer.cpp
  src/core/sketch_svg.cpp
)
target_include_directories(ril_interpreter PUBLIC include)
target_link_libraries(ril_interpreter yaml-cpp nlohmann_json::nlohmann_json tinyxml2::tinyxml2)

# Graphviz rendering of the topological map (PNG/SVG), ROS-free.
add_library(ril_interpreter_render src/render/graph_render.cpp)
target_include_directories(ril_interpreter_render PUBLIC include PRIVATE ${GVC_INCLUDE_DIRS})
target_link_libraries(ril_interpreter_render ${GVC_LIBRARIES})

# Sketch pictures (SVG as text, PNG with cairo), ROS-free.
add_library(ril_interpreter_sketch_render src/render/sketch_render.cpp)
target_include_directories(ril_interpreter_sketch_render PUBLIC include PRIVATE ${CAIRO_INCLUDE_DIRS})
target_link_libraries(ril_interpreter_sketch_render ril_interpreter ${CAIRO_LIBRARIES})

# ROS <-> core translation, shared by the nodes.
add_library(ril_interpreter_ros src/ros/msg_conversion.cpp)
target_include_directories(ril_interpreter_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(ril_interpreter_ros ril_interpreter ${catkin_LIBRARIES})
add_dependencies(ril_interpreter_ros ${catkin_EXPORTED_TARGETS})

add_executable(ril_parse src/tools/ril_parse.cpp)
target_link_libraries(ril_parse ril_interpreter ril_interpreter_render)
target_compile_definitions(ril_parse PRIVATE RIL_DEFAULT_LEXICON="${RIL_LEXICON}")

add_executable(ril_sketch src/tools/ril_sketch.cpp)
target_link_libraries(ril_sketch ril_interpreter ril_interpreter_render ril_interpreter_sketch_render)
target_compile_definitions(ril_sketch PRIVATE RIL_DEFAULT_LEXICON="${RIL_LEXICON}")

add_executable(ril_bench bench/ril_bench.cpp)
target_link_libraries(ril_bench ril_interpreter)
target_compile_definitions(ril_bench PRIVATE RIL_DEFAULT_LEXICON="${RIL_LEXICON}")

add_executable(roundtrip_bench_node bench/roundtrip_bench_node.cpp)
target_include_directories(roundtrip_bench_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(roundtrip_bench_node ril_interpreter ${catkin_LIBRARIES})
add_dependencies(roundtrip_bench_node ${catkin_EXPORTED_TARGETS})

add_executable(ril_interpreter_node src/nodes/ril_interpreter_node.cpp)
target_link_libraries(ril_interpreter_node ril_interpreter_ros)

add_executable(route_client_node src/nodes/route_client_node.cpp)
target_link_libraries(route_client_node ril_interpreter_ros ril_interpreter_render)

install(TARGETS ril_interpreter ril_interpreter_render ril_interpreter_ros ril_interpreter_sketch_render
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS ril_parse ril_sketch ril_interpreter_node route_client_node ril_bench roundtrip_bench_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/ril_interpreter/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY web launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/sketch_server DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(ril_interpreter_test
    test/test_lexicon.cpp
    test/test_ril_syntax.cpp
    test/test_robustness.cpp
    test/test_golden.cpp
    test/test_english.cpp
    test/test_topological_map.cpp
    test/test_format.cpp
  )
  target_link_libraries(ril_interpreter_test ril_interpreter gtest_main)
  target_compile_definitions(ril_interpreter_test PRIVATE
    RIL_DEFAULT_LEXICON="${RIL_LEXICON}"
    RIL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../tests/data/golden")

  catkin_add_gtest(ril_sketch_test test/test_sketch.cpp)
  target_link_libraries(ril_sketch_test ril_interpreter ril_interpreter_sketch_render gtest_main)
  target_compile_definitions(ril_sketch_test PRIVATE
    RIL_DEFAULT_LEXICON="${RIL_LEXICON}"
    RIL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../tests/data/golden"
    RIL_SKETCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../tests/data/sketches")
endif()
