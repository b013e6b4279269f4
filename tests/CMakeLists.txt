cmake_minimum_required(VERSION 3.10)
project(ril_system_tests)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(interpreter_node.test)
  add_rostest(sim_node.test)
  add_rostest(sim_stereo_depth.test)
  add_rostest(sim_walking.test)
  add_rostest(sim_late_consumer.test)
  add_rostest(anchoring_node.test)
  add_rostest(footstep_planner.test)
  add_rostest(footstep_planner_lock_step.test)
  add_rostest(obstacle_map.test)
  add_rostest(sketch_page.test ARGS artifact_dir:=${CATKIN_TEST_RESULTS_DIR}/ril_system_tests/sketch_page)

  # Issue 7's acceptance runs: routes walked by the whole stack (launch/route_demo.launch), each
  # run's report kept with the test results.
  set(route_runs ${CATKIN_TEST_RESULTS_DIR}/ril_system_tests/route_runs)
  # Two runs stay out to keep CI within its hour, scripts/route_matrix.py walks both:
  # lidl_around_to_saturn runs as faults_mid_route.test (issue 19: the same route and judge,
  # with the obstacle map, anchoring and the footstep planner killed on the way), and
  # station_to_lidl is walked step for step by one_wrong_instruction (the same route with one
  # repaired instruction: 110-114 steps, the same drift, on seeds 1-3).
  foreach(run fig2 experiment1 townhall_to_saturn saturn_to_mcdonalds mcdonalds_to_station
          one_wrong_instruction two_wrong_instructions)
    add_rostest(route_${run}.test ARGS output_dir:=${route_runs}/${run})
  endforeach()
  add_rostest(faults_mid_route.test ARGS output_dir:=${route_runs}/faults_mid_route)
  add_rostest(faults_simulator_lost.test ARGS output_dir:=${route_runs}/faults_simulator_lost)
  add_rostest(topic_garbage.test ARGS output_dir:=${route_runs}/topic_garbage)
  add_rostest(free_running.test ARGS output_dir:=${route_runs}/free_running)
  add_rostest(garbage_mid_route.test ARGS output_dir:=${route_runs}/garbage_mid_route)
  # The city with Burger King's logo swapped for a facade (station_to_lidl.yaml, unrecognisable).
  set(unrecognisable_world ${CMAKE_CURRENT_BINARY_DIR}/unrecognisable/miniature_city.world)
  get_filename_component(tests_dir ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)  # src/ links to tests/
  add_custom_command(OUTPUT ${unrecognisable_world}
    COMMAND /usr/bin/python3 ${tests_dir}/scripts/make_unrecognisable_world.py
            --landmark BurgerKing --texture facade_3 --out ${unrecognisable_world}
    DEPENDS ${tests_dir}/scripts/make_unrecognisable_world.py ${tests_dir}/../worlds/miniature_city.world)
  add_custom_target(unrecognisable_world ALL DEPENDS ${unrecognisable_world})
  add_rostest(route_unrecognisable.test ARGS output_dir:=${route_runs}/unrecognisable world:=${unrecognisable_world})
  # Issue 16: generated routes of new shapes, walked the same way (tests/generated/*.test and
  # data/routes/generated/, written by route_grounding's generate_route_runs).
  file(GLOB generated_runs CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/generated/*.test)
  foreach(test ${generated_runs})
    get_filename_component(run ${test} NAME_WE)
    add_rostest(${test} ARGS output_dir:=${route_runs}/${run})
  endforeach()
endif()
