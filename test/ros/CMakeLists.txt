# DDS-free parts of the layer.
add_executable(test_ros_parameters parameters_test.cpp names_test.cpp node_test.cpp
                                   test_environment_test.cpp)
target_link_libraries(test_ros_parameters PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
target_compile_definitions(test_ros_parameters PRIVATE
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_ros_parameters DISCOVERY_TIMEOUT 120)

# Multi-process tests over UDP loopback.
add_executable(orchard_nav_test_echo_peer echo_peer.cpp)
target_link_libraries(orchard_nav_test_echo_peer PRIVATE orchard_nav_ros orchard_nav_warnings)

add_executable(test_ros_two_process two_process_test.cpp discovery_info_test.cpp)
target_link_libraries(test_ros_two_process PRIVATE orchard_nav_ros orchard_nav_warnings
                                              GTest::gtest_main)
target_compile_definitions(test_ros_two_process PRIVATE
  ECHO_PEER_PATH="$<TARGET_FILE:orchard_nav_test_echo_peer>")
add_dependencies(test_ros_two_process orchard_nav_test_echo_peer)
gtest_discover_tests(test_ros_two_process DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 120 LABELS dds)

add_subdirectory(cyclone)
