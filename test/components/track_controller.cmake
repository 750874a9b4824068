# track_controller component: conversions without DDS, the node over DDS in one process, and
# the built executable as a child process.
if(TARGET orchard_nav_controller)
  add_executable(test_components_track_controller_conversions track_controller_conversions_test.cpp)
  target_include_directories(test_components_track_controller_conversions PRIVATE
    ${PROJECT_SOURCE_DIR}/src/components)
  target_link_libraries(test_components_track_controller_conversions PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_components_track_controller_conversions DISCOVERY_TIMEOUT 120)

  add_executable(test_components_track_controller_node track_controller_node_test.cpp)
  target_include_directories(test_components_track_controller_node PRIVATE
    ${PROJECT_SOURCE_DIR}/test/ros)
  target_link_libraries(test_components_track_controller_node PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_components_track_controller_node DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 60 LABELS dds)

  if(TARGET orchard_nav_track_controller)
    add_executable(test_components_track_controller_process track_controller_process_test.cpp)
    target_include_directories(test_components_track_controller_process PRIVATE
      ${PROJECT_SOURCE_DIR}/test/ros)
    target_link_libraries(test_components_track_controller_process PRIVATE
      orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
    target_compile_definitions(test_components_track_controller_process PRIVATE
      TRACK_CONTROLLER_PATH="$<TARGET_FILE:orchard_nav_track_controller>"
      PARAMS_FILE="${PROJECT_SOURCE_DIR}/params/track_controller.yaml")
    add_dependencies(test_components_track_controller_process orchard_nav_track_controller)
    gtest_discover_tests(test_components_track_controller_process DISCOVERY_TIMEOUT 120
      PROPERTIES TIMEOUT 60 LABELS dds)
  endif()
endif()
