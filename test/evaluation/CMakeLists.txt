foreach(topic geometry metrics report waypoint)
  add_executable(test_evaluation_${topic} test_evaluation_${topic}.cpp)
  target_link_libraries(test_evaluation_${topic} PRIVATE orchard_nav_evaluation
                                                         orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_evaluation_${topic} DISCOVERY_TIMEOUT 120
                       PROPERTIES LABELS evaluation)
endforeach()
