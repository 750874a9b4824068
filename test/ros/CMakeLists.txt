# DDS-free parts of the layer.
add_executable(test_ros_parameters parameters_test.cpp names_test.cpp node_test.cpp
                                   context_test.cpp service_client_test.cpp test_environment_test.cpp
                                   sample_deduplicator_test.cpp ros_args_test.cpp
                                   service_reply_rule_test.cpp discovery_settings_test.cpp)
target_link_libraries(test_ros_parameters PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
target_compile_definitions(test_ros_parameters PRIVATE
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_ros_parameters DISCOVERY_TIMEOUT 120)

add_executable(test_ros_time time_test.cpp)
target_link_libraries(test_ros_time PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_ros_time DISCOVERY_TIMEOUT 120)

# Multi-process tests over UDP loopback.
add_executable(orchard_nav_test_echo_peer echo_peer.cpp)
target_link_libraries(orchard_nav_test_echo_peer PRIVATE orchard_nav_ros orchard_nav_warnings)

add_executable(test_ros_two_process two_process_test.cpp discovery_info_test.cpp
                                    stall_test.cpp)
target_link_libraries(test_ros_two_process PRIVATE orchard_nav_ros orchard_nav_warnings
                                              GTest::gtest_main)
target_compile_definitions(test_ros_two_process PRIVATE
  ECHO_PEER_PATH="$<TARGET_FILE:orchard_nav_test_echo_peer>")
add_dependencies(test_ros_two_process orchard_nav_test_echo_peer)
gtest_discover_tests(test_ros_two_process DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 120 LABELS dds)

# A subscription that hears volatile and transient-local publishers (two participants, loopback).
add_executable(test_ros_any_durability any_durability_test.cpp)
target_link_libraries(test_ros_any_durability PRIVATE orchard_nav_ros orchard_nav_warnings
                                                  GTest::gtest_main)
gtest_discover_tests(test_ros_any_durability DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 60 LABELS dds)

# /rosout: records, late reader, --log-level, --disable-rosout-logs (two participants).
add_executable(test_ros_rosout rosout_test.cpp)
target_link_libraries(test_ros_rosout PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_ros_rosout DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 60 LABELS dds)

add_subdirectory(cyclone)

# Discovery settings (ROS_AUTOMATIC_DISCOVERY_RANGE, ROS_STATIC_PEERS, ROS_LOCALHOST_ONLY,
# ROS_DISCOVERY_SERVER) between probe processes in network namespaces the test makes (root).
add_executable(orchard_nav_test_discovery_probe discovery_probe.cpp)
target_link_libraries(orchard_nav_test_discovery_probe PRIVATE orchard_nav_ros orchard_nav_warnings)
add_executable(test_ros_discovery discovery_test.cpp)
target_link_libraries(test_ros_discovery PRIVATE orchard_nav_warnings GTest::gtest_main)
target_include_directories(test_ros_discovery PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(test_ros_discovery PRIVATE
  DISCOVERY_PROBE_PATH="$<TARGET_FILE:orchard_nav_test_discovery_probe>")
add_dependencies(test_ros_discovery orchard_nav_test_discovery_probe)
gtest_discover_tests(test_ros_discovery DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 120 LABELS dds)

# ~/get_type_description answered to a raw Fast DDS client, checked against Jazzy's hashes.
find_package(OpenSSL REQUIRED)
add_executable(test_ros_type_description type_description_test.cpp)
target_link_libraries(test_ros_type_description PRIVATE orchard_nav_ros orchard_nav_warnings
                                                     OpenSSL::Crypto GTest::gtest_main)
target_include_directories(test_ros_type_description PRIVATE ${PROJECT_SOURCE_DIR}/test/components)
target_compile_definitions(test_ros_type_description PRIVATE IDL_DIR="${PROJECT_SOURCE_DIR}/idl")
gtest_discover_tests(test_ros_type_description DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 60 LABELS dds)

# ~/get_type_description on each node of orchard_nav_container.
if(TARGET orchard_nav_container)
  add_executable(test_ros_type_description_nodes type_description_nodes_test.cpp)
  target_link_libraries(test_ros_type_description_nodes PRIVATE orchard_nav_ros
                                                              orchard_nav_warnings GTest::gtest_main)
  target_include_directories(test_ros_type_description_nodes PRIVATE
                             ${PROJECT_SOURCE_DIR}/test/components)
  target_compile_definitions(test_ros_type_description_nodes PRIVATE
                             CONTAINER_PATH="$<TARGET_FILE:orchard_nav_container>")
  add_dependencies(test_ros_type_description_nodes orchard_nav_container)
  gtest_discover_tests(test_ros_type_description_nodes DISCOVERY_TIMEOUT 120
                       PROPERTIES TIMEOUT 180 LABELS dds)
endif()
