# The schema table type (no DDS): ranges, structured errors, rows on nested members.
add_executable(test_parameters_schema test_schema.cpp)
target_link_libraries(test_parameters_schema PRIVATE
  orchard_nav_parameter_schema orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_parameters_schema DISCOVERY_TIMEOUT 120)

# The core schemas against their structs' validate() (no DDS), when those cores are built (a
# subset such as the sanitizers' "geometry;controller" has not all of them).
if(TARGET orchard_nav_planner AND TARGET orchard_nav_controller AND TARGET orchard_nav_perception)
  add_executable(test_parameters_core_schemas test_core_schemas.cpp)
  target_link_libraries(test_parameters_core_schemas PRIVATE
    orchard_nav_planner orchard_nav_controller orchard_nav_perception orchard_nav_warnings
    GTest::gtest_main)
  gtest_discover_tests(test_parameters_core_schemas DISCOVERY_TIMEOUT 120)
endif()
