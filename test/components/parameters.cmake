# The parameter services and /parameter_events of the node executables and the container, used
# by a client written directly on Fast DDS (what `ros2 param` does).
if(TARGET orchard_nav_track_controller AND TARGET orchard_nav_container
   AND TARGET orchard_nav_perception_node)
  add_executable(test_components_parameter_services parameter_services_test.cpp)
  target_include_directories(test_components_parameter_services PRIVATE
    ${PROJECT_SOURCE_DIR}/test/ros)
  target_link_libraries(test_components_parameter_services PRIVATE
    orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
  target_compile_definitions(test_components_parameter_services PRIVATE
    TRACK_CONTROLLER_PATH="$<TARGET_FILE:orchard_nav_track_controller>"
    CONTAINER_PATH="$<TARGET_FILE:orchard_nav_container>"
    PERCEPTION_PATH="$<TARGET_FILE:orchard_nav_perception_node>"
    PERCEPTION_PARAMS="${PROJECT_SOURCE_DIR}/params/perception.yaml"
    SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_components_parameter_services orchard_nav_track_controller
    orchard_nav_container orchard_nav_perception_node)
  if(TARGET orchard_nav_bridge)
    target_compile_definitions(test_components_parameter_services PRIVATE
      BRIDGE_PATH="$<TARGET_FILE:orchard_nav_bridge>"
      BRIDGE_PARAMS="${PROJECT_SOURCE_DIR}/params/bridge.yaml")
    add_dependencies(test_components_parameter_services orchard_nav_bridge)
  endif()
  gtest_discover_tests(test_components_parameter_services DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 120 LABELS dds)
endif()

# `ros2 param dump` loaded back with --params-file, for perception and the planner.
if(TARGET orchard_nav_perception_node AND TARGET orchard_nav_planner_node)
  add_executable(test_components_parameter_dump parameter_dump_test.cpp)
  target_include_directories(test_components_parameter_dump PRIVATE
    ${PROJECT_SOURCE_DIR}/test/ros)
  target_link_libraries(test_components_parameter_dump PRIVATE
    orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
  target_compile_definitions(test_components_parameter_dump PRIVATE
    PERCEPTION_PATH="$<TARGET_FILE:orchard_nav_perception_node>"
    PLANNER_PATH="$<TARGET_FILE:orchard_nav_planner_node>"
    PERCEPTION_PARAMS="${PROJECT_SOURCE_DIR}/params/perception.yaml"
    PLANNER_PARAMS="${PROJECT_SOURCE_DIR}/params/planner.yaml")
  add_dependencies(test_components_parameter_dump orchard_nav_perception_node
    orchard_nav_planner_node)
  gtest_discover_tests(test_components_parameter_dump DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 120 LABELS dds)
endif()

# The schemas, docs/parameters.md's generated tables and params/<node>.yaml agree (no DDS); the
# docs hold the bridge's table, so only where the bridge is built.
if(TARGET orchard_nav_parameter_tables AND TARGET orchard_nav_bridge_core)
  add_test(NAME ParameterTables.DocsAndParameterFilesMatchTheSchemas
    COMMAND orchard_nav_parameter_tables --check ${PROJECT_SOURCE_DIR}/docs/parameters.md
            --check-params ${PROJECT_SOURCE_DIR}/params)
  # ... and names what a parameter file gets wrong (the other nodes' files are absent there).
  set(bad_params ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_params)
  add_test(NAME ParameterTables.ABadArrayInAParameterFileIsNamed
    COMMAND orchard_nav_parameter_tables --check-params ${bad_params})
  set_tests_properties(ParameterTables.ABadArrayInAParameterFileIsNamed PROPERTIES
    PASS_REGULAR_EXPRESSION "sim.yaml: initial_pose: expected a double array of 3 elements, each finite, got \\[0.0, 0.0\\]")
  add_test(NAME ParameterTables.ABadChoiceInAStringArrayIsNamed
    COMMAND orchard_nav_parameter_tables --check-params ${bad_params})
  set_tests_properties(ParameterTables.ABadChoiceInAStringArrayIsNamed PROPERTIES
    PASS_REGULAR_EXPRESSION "bridge.yaml: topic_qos: expected a string array, each one of best_effort reliable latched, got \\[\"fastest\"\\]")
endif()
