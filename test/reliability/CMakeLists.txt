# Reliability tests (issue 8): faults over DDS with the simulator, bad input from a foreign
# (Cyclone DDS) publisher, and the replay of the fuzz corpora. Every test carries LABELS
# reliability; the DDS ones claim their ROS domain with domain_lease.hpp and are RUN_SERIAL
# (each starts up to five nodes and asserts wire timings such as "zero Twist within 0.3 s",
# which must not compete with another test's stack under ctest -j).
set(reliability_nodes orchard_nav_sim_node orchard_nav_perception_node orchard_nav_planner_node
                      orchard_nav_track_controller)
set(reliability_have_nodes TRUE)
foreach(node IN LISTS reliability_nodes)
  if(NOT TARGET ${node})
    set(reliability_have_nodes FALSE)
  endif()
endforeach()

# Paths of the node executables and the shipped parameter files, for the process tests.
function(reliability_node_paths target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/test/ros
                                               ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    SIM_PATH="$<TARGET_FILE:orchard_nav_sim_node>"
    PERCEPTION_PATH="$<TARGET_FILE:orchard_nav_perception_node>"
    PLANNER_PATH="$<TARGET_FILE:orchard_nav_planner_node>"
    TRACK_CONTROLLER_PATH="$<TARGET_FILE:orchard_nav_track_controller>"
    ODOM_RELAY_PATH="$<TARGET_FILE:orchard_nav_test_odom_relay>"
    PARAMS_DIR="${PROJECT_SOURCE_DIR}/params")
  add_dependencies(${target} ${reliability_nodes} orchard_nav_test_odom_relay)
endfunction()

if(reliability_have_nodes)
  add_executable(orchard_nav_test_odom_relay odom_relay.cpp)
  target_link_libraries(orchard_nav_test_odom_relay PRIVATE orchard_nav_ros orchard_nav_warnings)

  add_executable(test_reliability_faults fault_test.cpp)
  reliability_node_paths(test_reliability_faults)
  target_link_libraries(test_reliability_faults
    PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_reliability_faults DISCOVERY_TIMEOUT 120
                       PROPERTIES TIMEOUT 90 LABELS "reliability;dds" RUN_SERIAL TRUE)
endif()

file(GLOB reliability_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part IN LISTS reliability_parts)
  include(${part})
endforeach()

# The soak programs' statistics and loop geometry (src/reliability/soak_stats.cpp,
# closed_loop.cpp), without DDS.
if(EXISTS ${PROJECT_SOURCE_DIR}/src/reliability/soak_stats.cpp)
  add_executable(test_reliability_soak_stats soak_stats_test.cpp closed_loop_test.cpp
                 ${PROJECT_SOURCE_DIR}/src/reliability/soak_stats.cpp
                 ${PROJECT_SOURCE_DIR}/src/reliability/closed_loop.cpp)
  target_include_directories(test_reliability_soak_stats PRIVATE
    ${PROJECT_SOURCE_DIR}/src/reliability)
  target_link_libraries(test_reliability_soak_stats PRIVATE orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_reliability_soak_stats DISCOVERY_TIMEOUT 120
                       PROPERTIES LABELS reliability)
endif()

# Live tuning in the closed loop: a lower speed limit set on the running controller and planner.
if(reliability_have_nodes)
  add_executable(test_reliability_live_tuning live_tuning_test.cpp)
  reliability_node_paths(test_reliability_live_tuning)
  target_include_directories(test_reliability_live_tuning PRIVATE
    ${PROJECT_SOURCE_DIR}/test/components)
  target_link_libraries(test_reliability_live_tuning
    PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_reliability_live_tuning DISCOVERY_TIMEOUT 120
                       PROPERTIES TIMEOUT 150 LABELS "reliability;dds" RUN_SERIAL TRUE)
endif()
