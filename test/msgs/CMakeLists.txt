add_executable(test_msgs_type_registry type_registry_test.cpp)
target_link_libraries(test_msgs_type_registry PRIVATE orchard_nav_msgdefs orchard_nav_warnings
                                                      GTest::gtest_main)
gtest_discover_tests(test_msgs_type_registry DISCOVERY_TIMEOUT 120)
