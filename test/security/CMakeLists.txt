# DDS-Security (SROS2 keystores, src/ros/security.cpp, scripts/make_keystore.sh). The settings
# test needs no DDS; the graph tests start orchard_nav_sim secured on a leased domain and are
# RUN_SERIAL (their handshakes and "the robot did not move" checks must not compete with
# another stack under ctest -j). One label, dds-security (ctest -L takes a regular expression, so
# -L security and -L dds both select it): gtest_discover_tests flattens a list value, so
# LABELS "security;dds" RUN_SERIAL TRUE would set LABELS to security and drop RUN_SERIAL.
add_executable(test_security_settings security_settings_test.cpp)
target_link_libraries(test_security_settings PRIVATE orchard_nav_ros orchard_nav_warnings
                                                     GTest::gtest_main)
gtest_discover_tests(test_security_settings DISCOVERY_TIMEOUT 120 PROPERTIES LABELS security)

set(security_nodes orchard_nav_sim_node orchard_nav_perception_node orchard_nav_planner_node
                   orchard_nav_track_controller)
set(security_have_nodes TRUE)
foreach(node IN LISTS security_nodes)
  if(NOT TARGET ${node})
    set(security_have_nodes FALSE)
  endif()
endforeach()

if(security_have_nodes)
  add_executable(test_security_graph secured_graph_test.cpp secured_stack_test.cpp)
  target_include_directories(test_security_graph PRIVATE ${PROJECT_SOURCE_DIR}/test/ros)
  target_compile_definitions(test_security_graph PRIVATE
    SIM_PATH="$<TARGET_FILE:orchard_nav_sim_node>"
    PERCEPTION_PATH="$<TARGET_FILE:orchard_nav_perception_node>"
    PLANNER_PATH="$<TARGET_FILE:orchard_nav_planner_node>"
    TRACK_CONTROLLER_PATH="$<TARGET_FILE:orchard_nav_track_controller>"
    PARAMS_DIR="${PROJECT_SOURCE_DIR}/params"
    SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_security_graph PRIVATE orchard_nav_ros orchard_nav_warnings
                                                    GTest::gtest_main)
  add_dependencies(test_security_graph ${security_nodes})
  # The unauthenticated participant of another vendor: a Cyclone DDS C program (types from
  # orchard_nav_msggen's IDL, test/interop/cyclone_types.cmake); left out without Cyclone.
  find_package(CycloneDDS CONFIG QUIET)
  find_program(CYCLONE_IDLC idlc)
  if(CycloneDDS_FOUND AND CYCLONE_IDLC)
    include(${PROJECT_SOURCE_DIR}/test/interop/cyclone_types.cmake)
    orchard_nav_add_cyclone_types(orchard_nav_test_security_cyclone_types TYPES
      builtin_interfaces/msg/Time std_msgs/msg/Header
      geometry_msgs/msg/Vector3 geometry_msgs/msg/Twist geometry_msgs/msg/Point
      geometry_msgs/msg/Quaternion geometry_msgs/msg/Pose geometry_msgs/msg/PoseArray
      geometry_msgs/msg/PoseWithCovariance geometry_msgs/msg/TwistWithCovariance
      nav_msgs/msg/Odometry)
    add_executable(orchard_nav_test_cyclone_intruder cyclone_intruder.c)
    target_include_directories(orchard_nav_test_cyclone_intruder PRIVATE
      ${PROJECT_SOURCE_DIR}/test/ros/cyclone)
    set_target_properties(orchard_nav_test_cyclone_intruder PROPERTIES C_STANDARD 99
                                                                      C_STANDARD_REQUIRED ON)
    target_link_libraries(orchard_nav_test_cyclone_intruder
      PRIVATE orchard_nav_test_security_cyclone_types orchard_nav_warnings m)
    target_sources(test_security_graph PRIVATE cyclone_intruder_test.cpp)
    target_compile_definitions(test_security_graph PRIVATE
      CYCLONE_INTRUDER_PATH="$<TARGET_FILE:orchard_nav_test_cyclone_intruder>")
    add_dependencies(test_security_graph orchard_nav_test_cyclone_intruder)
  else()
    message(STATUS "Cyclone DDS not found: the unauthenticated Cyclone participant test is left out")
  endif()
  gtest_discover_tests(test_security_graph DISCOVERY_TIMEOUT 120
                       PROPERTIES TIMEOUT 120 LABELS dds-security RUN_SERIAL TRUE)
endif()

# The avoidance smoke scenario through `orchard_nav run --keystore` (its own keystore on a
# leased domain); RUN_SERIAL as the unsecured smoke run.
if(security_have_nodes AND TARGET orchard_nav)
  add_executable(test_security_runner secured_runner_test.cpp)
  target_include_directories(test_security_runner PRIVATE ${PROJECT_SOURCE_DIR}/test/ros
                                                          ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(test_security_runner PRIVATE
    CLI_PATH="$<TARGET_FILE:orchard_nav>"
    SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_security_runner PRIVATE orchard_nav_warnings GTest::gtest_main)
  add_dependencies(test_security_runner orchard_nav ${security_nodes})
  gtest_discover_tests(test_security_runner DISCOVERY_TIMEOUT 120
                       PROPERTIES TIMEOUT 300 LABELS dds-security RUN_SERIAL TRUE)
endif()
