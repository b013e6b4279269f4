cmake_minimum_required(VERSION 3.10)
project(route_grounding)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
# Their lexicon and appearance models (<package>_SOURCE_PREFIX, devel space).
find_package(ril_interpreter REQUIRED)
find_package(landmark_anchoring REQUIRED)

catkin_package(INCLUDE_DIRS include LIBRARIES route_grounding_generator route_grounding_harness
  CATKIN_DEPENDS ode_humanoid_sim)

set(RIL_LEXICON ${ril_interpreter_SOURCE_PREFIX}/config/lexicon.yaml)
set(CITY_WORLD ${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world)
set(ANCHORING_MODELS ${landmark_anchoring_SOURCE_PREFIX}/models)

# ROS-free core: the route generator and the check of a route against the world. It links the
# simulator's world loader (this workspace's target).
add_library(route_grounding_generator
  src/street_grid.cpp
  src/route_generator.cpp
  src/route_validation.cpp
  src/lexicon_names.cpp
)
target_include_directories(route_grounding_generator PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(route_grounding_generator PUBLIC ode_humanoid_sim_world yaml-cpp)

# ROS-free core: the grounding harness (interpreter core, anchoring core and follower core, the
# perception stand-in), all this workspace's targets.
add_library(route_grounding_harness
  src/route_conversion.cpp
  src/perception_stand_in.cpp
  src/grounding_harness.cpp
)
target_include_directories(route_grounding_harness PUBLIC include)
target_link_libraries(route_grounding_harness PUBLIC route_grounding_generator ril_interpreter landmark_anchoring
  route_follower)

# Arrival per form and context over generated routes (not a test; docs/benchmarks.md):
# devel/lib/route_grounding/grounding_bench --routes N --seed S [--english]
add_executable(grounding_bench tools/grounding_bench.cpp)
target_link_libraries(grounding_bench route_grounding_harness)
target_compile_definitions(grounding_bench PRIVATE CITY_WORLD="${CITY_WORLD}" RIL_LEXICON="${RIL_LEXICON}"
  ANCHORING_MODELS="${ANCHORING_MODELS}")

# Generated routes as route rostests' data (tests/generated/; not a test, its output is committed):
# devel/lib/route_grounding/generate_route_runs --seed 16 --pick 10 --out tests/data/routes/generated
#   --tests tests/generated
add_executable(generate_route_runs tools/generate_route_runs.cpp)
target_link_libraries(generate_route_runs route_grounding_harness)
target_compile_definitions(generate_route_runs PRIVATE CITY_WORLD="${CITY_WORLD}" RIL_LEXICON="${RIL_LEXICON}"
  ANCHORING_MODELS="${ANCHORING_MODELS}")

install(TARGETS route_grounding_generator route_grounding_harness grounding_bench generate_route_runs
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/route_grounding/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(route_generator_test test/test_route_generator.cpp)
  target_link_libraries(route_generator_test route_grounding_generator ril_interpreter gtest_main)
  target_compile_definitions(route_generator_test PRIVATE CITY_WORLD="${CITY_WORLD}" RIL_LEXICON="${RIL_LEXICON}")

  # The harness, and its conversion of the route checked against the nodes' own (ril_msgs: the
  # ROS libraries of the interpreter, the follower and the anchoring; no roscore).
  catkin_add_gtest(grounding_harness_test test/test_grounding_harness.cpp TIMEOUT 300)
  target_link_libraries(grounding_harness_test route_grounding_harness ril_interpreter_ros route_follower_ros
    landmark_anchoring_ros gtest_main)
  target_compile_definitions(grounding_harness_test PRIVATE CITY_WORLD="${CITY_WORLD}" RIL_LEXICON="${RIL_LEXICON}"
    ANCHORING_MODELS="${ANCHORING_MODELS}"
    FIG2_RIL="${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/routes/fig2_townhall_to_railway.ril"
    FIG2_EN="${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/routes/fig2_townhall_to_railway.en"
    REPO_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/../.." ROUTE_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../tests/data/routes")

  # Issue 16's bar: 99 % of generated routes arrive (1300 routes walked; well under a minute).
  catkin_add_gtest(grounding_arrival_test test/test_arrival.cpp TIMEOUT 300)
  target_link_libraries(grounding_arrival_test route_grounding_harness gtest_main)
  target_compile_definitions(grounding_arrival_test PRIVATE CITY_WORLD="${CITY_WORLD}" RIL_LEXICON="${RIL_LEXICON}"
    ANCHORING_MODELS="${ANCHORING_MODELS}")
endif()
