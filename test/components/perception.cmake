# perception component: conversions without DDS, and the node over DDS in one process. Included
# from test/components/CMakeLists.txt.
if(TARGET orchard_nav_perception AND TARGET orchard_nav_components)
  add_executable(test_components_perception_conversions
    ${CMAKE_CURRENT_LIST_DIR}/perception_conversions_test.cpp)
  target_include_directories(test_components_perception_conversions PRIVATE
    ${PROJECT_SOURCE_DIR}/src/components)
  target_link_libraries(test_components_perception_conversions PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_components_perception_conversions DISCOVERY_TIMEOUT 120)

  # The synthetic scans of test/perception/synthetic_clouds.hpp feed the node test.
  add_executable(test_components_perception_node ${CMAKE_CURRENT_LIST_DIR}/perception_node_test.cpp)
  target_include_directories(test_components_perception_node PRIVATE
    ${PROJECT_SOURCE_DIR}/src/components ${PROJECT_SOURCE_DIR}/test/ros
    ${PROJECT_SOURCE_DIR}/test/perception)
  target_link_libraries(test_components_perception_node PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  target_compile_definitions(test_components_perception_node PRIVATE
    PERCEPTION_PARAMS_FILE="${PROJECT_SOURCE_DIR}/params/perception.yaml")
  gtest_discover_tests(test_components_perception_node DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 60 LABELS dds)
endif()

# The by-hand smoke check of sim + perception (see the file comment); not a test.
if(TARGET orchard_nav_perception AND TARGET orchard_nav_sim AND TARGET orchard_nav_components)
  add_executable(perception_smoke_listener EXCLUDE_FROM_ALL
    ${CMAKE_CURRENT_LIST_DIR}/perception_smoke_listener.cpp)
  target_include_directories(perception_smoke_listener PRIVATE ${PROJECT_SOURCE_DIR}/src/components)
  target_link_libraries(perception_smoke_listener PRIVATE orchard_nav_components orchard_nav_warnings)
endif()
