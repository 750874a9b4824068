# The avoidance experiment through the core libraries without DDS: the scenario's done criteria
# (goal, no collision, paper safety margin, return to the path) must hold, trial by trial.
add_test(NAME closed_loop_ci_smoke
         COMMAND orchard_nav_closed_loop_tool ${PROJECT_SOURCE_DIR}/params/scenarios/ci_smoke.yaml)
set_tests_properties(closed_loop_ci_smoke PROPERTIES LABELS closed_loop TIMEOUT 600)

# The scenario overrides through the nodes' parameter schemas (no DDS).
add_executable(test_closed_loop_scenario_config scenario_config_test.cpp)
target_link_libraries(test_closed_loop_scenario_config PRIVATE
  orchard_nav_closed_loop orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_closed_loop_scenario_config DISCOVERY_TIMEOUT 120)
