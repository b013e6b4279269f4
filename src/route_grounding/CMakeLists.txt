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

catkin_package(INCLUDE_DIRS include LIBRARIES route_grounding_generator CATKIN_DEPENDS ode_humanoid_sim)

# ROS-free core: the route generator and the check of a route against the world. It links the
# simulator's world loader (this workspace's target).
add_library(route_grounding_generator
  src/street_grid.cpp
  src/route_generator.cpp
  src/route_validation.cpp
)
target_include_directories(route_grounding_generator PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(route_grounding_generator PUBLIC ode_humanoid_sim_world)

install(TARGETS route_grounding_generator
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/route_grounding/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The interpreter core reads every generated route (its library target in this workspace).
  find_package(yaml-cpp REQUIRED)
  catkin_add_gtest(route_generator_test test/test_route_generator.cpp)
  target_link_libraries(route_generator_test route_grounding_generator ril_interpreter yaml-cpp gtest_main)
  target_compile_definitions(route_generator_test PRIVATE
    CITY_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/../../worlds/miniature_city.world"
    RIL_LEXICON="${CMAKE_CURRENT_SOURCE_DIR}/../ril_interpreter/config/lexicon.yaml")
endif()
