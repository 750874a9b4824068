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
include(${PROJECT_SOURCE_DIR}/cmake/cyclone_test_programs.cmake)
orchard_nav_add_cyclone_types(orchard_nav_test_reliability_types TYPES
  builtin_interfaces/msg/Time std_msgs/msg/Header
  std_msgs/msg/MultiArrayDimension std_msgs/msg/MultiArrayLayout std_msgs/msg/Float32MultiArray
  geometry_msgs/msg/Vector3 geometry_msgs/msg/Twist geometry_msgs/msg/Point
  geometry_msgs/msg/Quaternion geometry_msgs/msg/Pose geometry_msgs/msg/PoseStamped
  geometry_msgs/msg/PoseArray geometry_msgs/msg/PoseWithCovariance
  geometry_msgs/msg/TwistWithCovariance nav_msgs/msg/Odometry nav_msgs/msg/Path
  sensor_msgs/msg/PointField sensor_msgs/msg/PointCloud2)

orchard_nav_add_cyclone_program(orchard_nav_test_bad_publisher SOURCES bad_publisher.c
                                TYPES orchard_nav_test_reliability_types)

add_executable(test_reliability_bad_input bad_input_test.cpp)
reliability_node_paths(test_reliability_bad_input)
target_compile_definitions(test_reliability_bad_input PRIVATE
  BAD_PUBLISHER_PATH="$<TARGET_FILE:orchard_nav_test_bad_publisher>")
add_dependencies(test_reliability_bad_input orchard_nav_test_bad_publisher)
target_link_libraries(test_reliability_bad_input
  PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_reliability_bad_input DISCOVERY_TIMEOUT 120
                     PROPERTIES TIMEOUT 90 LABELS "reliability;dds" RUN_SERIAL TRUE)
