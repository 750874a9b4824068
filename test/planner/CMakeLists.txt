# Unit tests of the Smooth-Planner core library.
foreach(topic bspline cost_terms front_end fused_map local_planner parameters replan_steps)
  add_executable(test_planner_${topic} test_${topic}.cpp)
  target_link_libraries(test_planner_${topic} PRIVATE orchard_nav_planner orchard_nav_warnings
                                                      GTest::gtest_main)
  gtest_discover_tests(test_planner_${topic} TEST_PREFIX "planner." DISCOVERY_TIMEOUT 120)
endforeach()
