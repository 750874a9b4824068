# Unit tests of the simulator core, one executable per topic.
foreach(topic shapes lidar vehicle collision world simulator yaml pacer)
  add_executable(test_sim_${topic} test_${topic}.cpp)
  target_link_libraries(test_sim_${topic} PRIVATE orchard_nav_sim orchard_nav_warnings
                                                  GTest::gtest_main)
  gtest_discover_tests(test_sim_${topic} TEST_PREFIX "sim." DISCOVERY_TIMEOUT 120)
endforeach()
target_compile_definitions(test_sim_yaml
  PRIVATE ORCHARD_NAV_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
