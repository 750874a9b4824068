# When a consumer declares an input lost (InputFreshness), without DDS. Included from
# test/components/CMakeLists.txt.
if(TARGET orchard_nav_components)
  add_executable(test_components_input_freshness
    ${CMAKE_CURRENT_LIST_DIR}/input_freshness_test.cpp)
  target_link_libraries(test_components_input_freshness PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_components_input_freshness DISCOVERY_TIMEOUT 120)
endif()
