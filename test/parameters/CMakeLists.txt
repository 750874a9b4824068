# The schema table type (no DDS): ranges, structured errors, rows on nested members.
add_executable(test_parameters_schema test_schema.cpp)
target_link_libraries(test_parameters_schema PRIVATE
  orchard_nav_parameter_schema orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_parameters_schema DISCOVERY_TIMEOUT 120)
