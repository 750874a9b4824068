# The /waypoints + /waypoint_speeds pairing the planner and the track controller share, without
# DDS. Included from test/components/CMakeLists.txt.
if(TARGET orchard_nav_components)
  add_executable(test_components_waypoint_pairing
    ${CMAKE_CURRENT_LIST_DIR}/waypoint_pairing_test.cpp)
  target_link_libraries(test_components_waypoint_pairing PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_components_waypoint_pairing DISCOVERY_TIMEOUT 120)
endif()
