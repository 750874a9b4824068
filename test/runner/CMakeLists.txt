# Runner tests: the scenario loader (unit), and the CI smoke scenario through the whole runner
# (orchard_nav run with the node processes over Fast DDS).
add_executable(test_runner_scenario test_scenario_loader.cpp)
target_link_libraries(test_runner_scenario PRIVATE orchard_nav_runner orchard_nav_warnings
                                                   GTest::gtest_main)
target_compile_definitions(test_runner_scenario
                           PRIVATE ORCHARD_NAV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/params/scenarios")
gtest_discover_tests(test_runner_scenario DISCOVERY_TIMEOUT 120)

# End to end: needs orchard_nav and the node executables of src/apps built (-DORCHARD_NAV_RUNNER_E2E
# =OFF leaves it out, e.g. for a partial build).
option(ORCHARD_NAV_RUNNER_E2E "Register the ci_smoke end-to-end runner test" ON)
if(TARGET orchard_nav AND ORCHARD_NAV_RUNNER_E2E)
  # On a leased domain (with_domain_lease.sh), as every test that starts nodes.
  add_test(NAME runner_ci_smoke_end_to_end
           COMMAND bash ${PROJECT_SOURCE_DIR}/test/ros/with_domain_lease.sh
                   ${CMAKE_COMMAND} -DORCHARD_NAV=$<TARGET_FILE:orchard_nav>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/params/scenarios/ci_smoke.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ci_smoke_out
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_ci_smoke.cmake)
  set_tests_properties(runner_ci_smoke_end_to_end PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
  orchard_nav_isolate_script_test(runner_ci_smoke_end_to_end)
endif()

# A scenario with node parameters the nodes would refuse stops before any process starts, each bad
# override named (no DDS: the check runs before the domain is claimed).
if(TARGET orchard_nav AND TARGET orchard_nav_components)
  add_test(NAME runner_refuses_bad_node_overrides
           COMMAND ${CMAKE_COMMAND} -DORCHARD_NAV=$<TARGET_FILE:orchard_nav>
                   -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_node_overrides.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad_overrides_out
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_overrides.cmake)
  set_tests_properties(runner_refuses_bad_node_overrides PROPERTIES TIMEOUT 60)
endif()

# Every shipped scenario loads and its node parameters fit the nodes' schemas (`run --check`).
if(TARGET orchard_nav AND TARGET orchard_nav_components)
  file(GLOB shipped_scenarios ${PROJECT_SOURCE_DIR}/params/scenarios/*.yaml)
  foreach(scenario IN LISTS shipped_scenarios)
    get_filename_component(stem ${scenario} NAME_WE)
    add_test(NAME runner_check_scenario_${stem} COMMAND orchard_nav run --check ${scenario})
    set_tests_properties(runner_check_scenario_${stem} PROPERTIES TIMEOUT 60
      PASS_REGULAR_EXPRESSION "node parameters are valid")
  endforeach()
endif()
