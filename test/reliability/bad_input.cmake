# Bad input from a foreign publisher: the Cyclone DDS C program bad_publisher.c and the test
# that points it at perception, planner and track_controller. Skipped (with a message) without
# Cyclone DDS, its idlc or the node executables.
find_package(CycloneDDS CONFIG QUIET)
find_program(CYCLONE_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT CYCLONE_IDLC OR NOT reliability_have_nodes)
  message(STATUS "Cyclone DDS (cyclonedds-dev, cyclonedds-tools) or the nodes not found: "
                 "test_reliability_bad_input is not built")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/test/interop/cyclone_types.cmake)
orchard_nav_add_cyclone_types(orchard_nav_test_reliability_types TYPES
  builtin_interfaces/msg/Time std_msgs/msg/Header
  std_msgs/msg/MultiArrayDimension std_msgs/msg/MultiArrayLayout std_msgs/msg/Float32MultiArray
  geometry_msgs/msg/Vector3 geometry_msgs/msg/Twist geometry_msgs/msg/Point
  geometry_msgs/msg/Quaternion geometry_msgs/msg/Pose geometry_msgs/msg/PoseStamped
  geometry_msgs/msg/PoseArray geometry_msgs/msg/PoseWithCovariance
  geometry_msgs/msg/TwistWithCovariance nav_msgs/msg/Odometry nav_msgs/msg/Path
  sensor_msgs/msg/PointField sensor_msgs/msg/PointCloud2)

add_executable(orchard_nav_test_bad_publisher bad_publisher.c)
target_include_directories(orchard_nav_test_bad_publisher PRIVATE
  ${PROJECT_SOURCE_DIR}/test/ros/cyclone)
set_target_properties(orchard_nav_test_bad_publisher PROPERTIES C_STANDARD 99
                                                                C_STANDARD_REQUIRED ON)
target_link_libraries(orchard_nav_test_bad_publisher
  PRIVATE orchard_nav_test_reliability_types orchard_nav_warnings m)

add_executable(test_reliability_bad_input bad_input_test.cpp)
reliability_node_paths(test_reliability_bad_input)
target_compile_definitions(test_reliability_bad_input PRIVATE
  BAD_PUBLISHER_PATH="$<TARGET_FILE:orchard_nav_test_bad_publisher>")
add_dependencies(test_reliability_bad_input orchard_nav_test_bad_publisher)
target_link_libraries(test_reliability_bad_input
  PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_reliability_bad_input DISCOVERY_TIMEOUT 120
                     PROPERTIES TIMEOUT 90 LABELS "reliability;dds" RUN_SERIAL TRUE)
