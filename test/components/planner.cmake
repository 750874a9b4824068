# planner component: conversions without DDS, and the node over DDS in one process. Included from
# test/components/CMakeLists.txt.
if(TARGET orchard_nav_planner AND TARGET orchard_nav_components)
  add_executable(test_components_planner_conversions
    ${CMAKE_CURRENT_LIST_DIR}/planner_conversions_test.cpp)
  target_include_directories(test_components_planner_conversions PRIVATE
    ${PROJECT_SOURCE_DIR}/src/components)
  target_link_libraries(test_components_planner_conversions PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_components_planner_conversions DISCOVERY_TIMEOUT 120)

  add_executable(test_components_planner_node ${CMAKE_CURRENT_LIST_DIR}/planner_node_test.cpp)
  target_include_directories(test_components_planner_node PRIVATE
    ${PROJECT_SOURCE_DIR}/test/ros)
  target_link_libraries(test_components_planner_node PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  target_compile_definitions(test_components_planner_node PRIVATE
    PLANNER_PARAMS_FILE="${PROJECT_SOURCE_DIR}/params/planner.yaml")
  gtest_discover_tests(test_components_planner_node DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 60 LABELS dds)
endif()
