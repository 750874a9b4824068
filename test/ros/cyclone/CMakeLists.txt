# Interop with a second DDS vendor: a Cyclone DDS C peer built from orchard_nav_msggen's
# --dds-names IDL, and a GoogleTest that exchanges messages and discovery data with it.
# Skipped (with a message) when Cyclone DDS or its IDL compiler is not installed.
find_package(CycloneDDS CONFIG QUIET)
find_program(CYCLONE_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT CYCLONE_IDLC)
  message(STATUS "Cyclone DDS (cyclonedds-dev, cyclonedds-tools) not found: "
                 "test_ros_cyclone_interop is not built")
  return()
endif()

# 1. Cyclone C types for the four echoed types, the type description service and every type
# they include, from
# orchard_nav_msggen's --dds-names IDL (written at build time, never committed).
include(${PROJECT_SOURCE_DIR}/cmake/cyclone_test_programs.cmake)
orchard_nav_add_cyclone_types(orchard_nav_test_cyclone_types TYPES
  builtin_interfaces/msg/Time std_msgs/msg/Header
  geometry_msgs/msg/Vector3 geometry_msgs/msg/Twist geometry_msgs/msg/Point
  geometry_msgs/msg/Quaternion geometry_msgs/msg/Pose geometry_msgs/msg/PoseStamped
  geometry_msgs/msg/PoseWithCovariance geometry_msgs/msg/TwistWithCovariance
  nav_msgs/msg/Odometry nav_msgs/msg/Path
  sensor_msgs/msg/PointField sensor_msgs/msg/PointCloud2
  type_description_interfaces/msg/FieldType type_description_interfaces/msg/Field
  type_description_interfaces/msg/IndividualTypeDescription
  type_description_interfaces/msg/TypeDescription type_description_interfaces/msg/TypeSource
  type_description_interfaces/msg/KeyValue
  type_description_interfaces/srv/GetTypeDescription_Request
  type_description_interfaces/srv/GetTypeDescription_Response)

# 2., 3. The peers, in C99 against the Cyclone DDS C API only.
orchard_nav_add_cyclone_program(orchard_nav_test_cyclone_peer SOURCES cyclone_peer.c peer_print.c
                                TYPES orchard_nav_test_cyclone_types)
orchard_nav_add_cyclone_program(orchard_nav_test_cyclone_discovery_peer
                                SOURCES cyclone_discovery_peer.c peer_print.c
                                TYPES orchard_nav_test_cyclone_types)

# 4. The test, on our Fast DDS layer.
orchard_nav_add_program_test(test_ros_cyclone_interop cyclone_interop_test.cpp TIMEOUT 120
  PATHS CYCLONE_PEER_PATH=orchard_nav_test_cyclone_peer)

# 5. Discovery with multicast off: our probe (test/ros/discovery_probe.cpp) and a Cyclone
# participant find each other through ROS_STATIC_PEERS / Cyclone's Peers across two network
# namespaces (root).
add_executable(test_ros_cyclone_discovery cyclone_discovery_test.cpp)
target_include_directories(test_ros_cyclone_discovery PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
                                                              ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(test_ros_cyclone_discovery PRIVATE orchard_nav_warnings GTest::gtest_main)
target_compile_definitions(test_ros_cyclone_discovery PRIVATE
  CYCLONE_DISCOVERY_PEER_PATH="$<TARGET_FILE:orchard_nav_test_cyclone_discovery_peer>"
  DISCOVERY_PROBE_PATH="$<TARGET_FILE:orchard_nav_test_discovery_probe>")
add_dependencies(test_ros_cyclone_discovery orchard_nav_test_cyclone_discovery_peer
                                            orchard_nav_test_discovery_probe)
gtest_discover_tests(test_ros_cyclone_discovery DISCOVERY_TIMEOUT 120
                     PROPERTIES TIMEOUT 120 LABELS dds)

# 6. ~/get_type_description called by a Cyclone DDS client (C API, idlc types).
orchard_nav_add_cyclone_program(orchard_nav_test_cyclone_type_description_client
                                SOURCES cyclone_type_description_client.c
                                TYPES orchard_nav_test_cyclone_types)
orchard_nav_add_program_test(test_ros_cyclone_type_description cyclone_type_description_test.cpp
  TIMEOUT 120 PATHS
  CYCLONE_TYPE_DESCRIPTION_CLIENT_PATH=orchard_nav_test_cyclone_type_description_client)
