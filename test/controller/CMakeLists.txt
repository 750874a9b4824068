# Unit and closed-loop tests of the track controller core (no DDS).
foreach(topic control_law mission plan_waypoints feasibility fsm closed_loop)
  add_executable(test_controller_${topic} test_${topic}.cpp)
  target_link_libraries(test_controller_${topic} PRIVATE orchard_nav_controller GTest::gtest_main
                        orchard_nav_warnings)
  target_include_directories(test_controller_${topic} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(test_controller_${topic} TEST_PREFIX "controller." DISCOVERY_TIMEOUT 120)
endforeach()
