# sim component: conversions and the world file without DDS; the node over DDS in one process.
if(TARGET orchard_nav_sim)
  add_executable(test_components_sim_conversions sim_conversions_test.cpp sim_world_file_test.cpp)
  target_include_directories(test_components_sim_conversions PRIVATE
    ${PROJECT_SOURCE_DIR}/src/components)
  target_link_libraries(test_components_sim_conversions PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_components_sim_conversions DISCOVERY_TIMEOUT 120)

  add_executable(test_components_sim_node sim_node_test.cpp)
  target_include_directories(test_components_sim_node PRIVATE
    ${PROJECT_SOURCE_DIR}/src/components ${PROJECT_SOURCE_DIR}/test/ros)
  target_link_libraries(test_components_sim_node PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_components_sim_node DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 60 LABELS dds)
endif()
