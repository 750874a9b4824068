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

# 1. IDL with the ROS 2 wire names, written at build time (never committed).
set(cyclone_idl ${CMAKE_CURRENT_BINARY_DIR}/idl)
set(cyclone_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(idl_stamp ${cyclone_idl}/.stamp)
add_custom_command(
  OUTPUT ${idl_stamp}
  COMMAND orchard_nav_msggen --dds-names ${cyclone_idl}
  COMMAND ${CMAKE_COMMAND} -E touch ${idl_stamp}
  DEPENDS orchard_nav_msggen
  COMMENT "Generating dds_-named IDL for Cyclone DDS")

# 2. idlc (C) for the four echoed types and every type they include, each into a folder that
# mirrors pkg/msg, because the generated headers include one another as "pkg/msg/Name.h".
set(cyclone_types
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
set(cyclone_sources "")
foreach(type IN LISTS cyclone_types)
  add_custom_command(
    OUTPUT ${cyclone_gen}/${type}.c ${cyclone_gen}/${type}.h
    COMMAND ${CYCLONE_IDLC} -l c -Wno-implicit-extensibility -I ${cyclone_idl} -b ${cyclone_idl}
            -o ${cyclone_gen} ${cyclone_idl}/${type}.idl
    DEPENDS ${idl_stamp}
    COMMENT "idlc ${type}")
  list(APPEND cyclone_sources ${cyclone_gen}/${type}.c)
endforeach()
add_library(orchard_nav_test_cyclone_types STATIC ${cyclone_sources})
target_include_directories(orchard_nav_test_cyclone_types PUBLIC ${cyclone_gen})
target_link_libraries(orchard_nav_test_cyclone_types PUBLIC CycloneDDS::ddsc)
target_compile_options(orchard_nav_test_cyclone_types PRIVATE -w)  # generated code

# 3. The peer, in C99 against the Cyclone DDS C API only.
add_executable(orchard_nav_test_cyclone_peer cyclone_peer.c peer_print.c)
set_target_properties(orchard_nav_test_cyclone_peer PROPERTIES C_STANDARD 99
                                                               C_STANDARD_REQUIRED ON)
target_link_libraries(orchard_nav_test_cyclone_peer
  PRIVATE orchard_nav_test_cyclone_types orchard_nav_warnings)

# 4. The test, on our Fast DDS layer.
add_executable(test_ros_cyclone_interop cyclone_interop_test.cpp)
target_include_directories(test_ros_cyclone_interop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_ros_cyclone_interop
  PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
target_compile_definitions(test_ros_cyclone_interop PRIVATE
  CYCLONE_PEER_PATH="$<TARGET_FILE:orchard_nav_test_cyclone_peer>")
add_dependencies(test_ros_cyclone_interop orchard_nav_test_cyclone_peer)
gtest_discover_tests(test_ros_cyclone_interop DISCOVERY_TIMEOUT 120
                     PROPERTIES TIMEOUT 120 LABELS dds)

# 5. Discovery with multicast off: our probe (test/ros/discovery_probe.cpp) and a Cyclone
# participant find each other through ROS_STATIC_PEERS / Cyclone's Peers across two network
# namespaces (root).
add_executable(orchard_nav_test_cyclone_discovery_peer cyclone_discovery_peer.c peer_print.c)
set_target_properties(orchard_nav_test_cyclone_discovery_peer PROPERTIES C_STANDARD 99
                                                                         C_STANDARD_REQUIRED ON)
target_link_libraries(orchard_nav_test_cyclone_discovery_peer
  PRIVATE orchard_nav_test_cyclone_types orchard_nav_warnings)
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
add_executable(orchard_nav_test_cyclone_type_description_client cyclone_type_description_client.c)
set_target_properties(orchard_nav_test_cyclone_type_description_client PROPERTIES
                      C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(orchard_nav_test_cyclone_type_description_client
  PRIVATE orchard_nav_test_cyclone_types orchard_nav_warnings)
add_executable(test_ros_cyclone_type_description cyclone_type_description_test.cpp)
target_include_directories(test_ros_cyclone_type_description PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_ros_cyclone_type_description
  PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
target_compile_definitions(test_ros_cyclone_type_description PRIVATE
  CYCLONE_TYPE_DESCRIPTION_CLIENT_PATH="$<TARGET_FILE:orchard_nav_test_cyclone_type_description_client>")
add_dependencies(test_ros_cyclone_type_description orchard_nav_test_cyclone_type_description_client)
gtest_discover_tests(test_ros_cyclone_type_description DISCOVERY_TIMEOUT 120
                     PROPERTIES TIMEOUT 120 LABELS dds)
