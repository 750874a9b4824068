# Deployment and node-swap checks (issue 7): the docker/ entrypoint as a script, shellcheck on
# every script, the Dockerfile's build stage, and the system running with one of our nodes
# replaced by a foreign (Cyclone DDS) one. None of them needs a Docker engine.

# 1. docker/entrypoint.sh against a fake node command (argv, environment, exit codes, exec),
# then the real sim through it (SIGTERM → clean exit) when that was built.
add_test(NAME interop_docker_entrypoint
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/entrypoint_test.sh
                 ${PROJECT_SOURCE_DIR}/docker/entrypoint.sh ${PROJECT_BINARY_DIR}/src/apps)
set_tests_properties(interop_docker_entrypoint PROPERTIES TIMEOUT 60 LABELS docker)
orchard_nav_isolate_script_test(interop_docker_entrypoint)

# 2. The Dockerfile builds with the same scripts as README and CI, copies every node, and
# installs every runtime library the node executables built in this tree link (ldd + dpkg -S).
add_test(NAME interop_dockerfile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dockerfile_test.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/src/apps)
set_tests_properties(interop_dockerfile PROPERTIES TIMEOUT 180 LABELS docker)

# docker/compose.yaml (+ compose.shm.yaml, --profile demo) with docker-compose config; skipped
# (exit 77) when docker-compose is not installed.
add_test(NAME interop_compose_config
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compose_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(interop_compose_config PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
                                                       LABELS docker)

# 3. shellcheck on scripts/, docker/ and .ci/run; skipped (exit 77) when it is not installed.
add_test(NAME interop_shellcheck
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shellcheck_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(interop_shellcheck PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS docker)

# 4. docker/fastdds_*.xml parse to what docker/README.md says, and our Context ignores the
# default XML profile's transports. Every test in its own process with the SHM profile as the
# default profile file (kept by the test environment: ORCHARD_NAV_TEST_ENV names it).
add_executable(test_interop_dds_profiles dds_profiles_test.cpp)
target_include_directories(test_interop_dds_profiles PRIVATE ${PROJECT_SOURCE_DIR}/test/ros)
target_link_libraries(test_interop_dds_profiles
  PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
target_compile_definitions(test_interop_dds_profiles PRIVATE
  DOCKER_DIR="${PROJECT_SOURCE_DIR}/docker")
gtest_discover_tests(test_interop_dds_profiles DISCOVERY_TIMEOUT 120
  PROPERTIES TIMEOUT 60 LABELS dds
             ENVIRONMENT FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/docker/fastdds_shm.xml
             ENVIRONMENT_MODIFICATION ORCHARD_NAV_TEST_ENV=set:FASTRTPS_DEFAULT_PROFILES_FILE)

# The host side of scripts/docker_check.sh (the stack in docker): gives the containers a
# mission and checks the run on /sim/ground_truth. Not a CTest: it needs the containers.
add_executable(orchard_nav_test_docker_stack_check docker_stack_check.cpp)
target_link_libraries(orchard_nav_test_docker_stack_check PRIVATE orchard_nav_ros orchard_nav_warnings)

# 5. Node swap: our sim driven by a Cyclone DDS C controller instead of ours.
find_package(CycloneDDS CONFIG QUIET)
find_program(CYCLONE_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT CYCLONE_IDLC OR NOT TARGET orchard_nav_sim_node)
  message(STATUS "Cyclone DDS (cyclonedds-dev, cyclonedds-tools) or orchard_nav_sim not found: "
                 "test_interop_node_swap is not built")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/cmake/cyclone_test_programs.cmake)
orchard_nav_add_cyclone_types(orchard_nav_test_interop_types TYPES
  builtin_interfaces/msg/Time std_msgs/msg/Header
  geometry_msgs/msg/Vector3 geometry_msgs/msg/Twist geometry_msgs/msg/Point
  geometry_msgs/msg/Quaternion geometry_msgs/msg/Pose geometry_msgs/msg/PoseArray
  geometry_msgs/msg/PoseWithCovariance geometry_msgs/msg/TwistWithCovariance
  nav_msgs/msg/Odometry
  std_msgs/msg/MultiArrayDimension std_msgs/msg/MultiArrayLayout std_msgs/msg/Float32MultiArray
  geometry_msgs/msg/Transform geometry_msgs/msg/TransformStamped tf2_msgs/msg/TFMessage
  rcl_interfaces/msg/Log)

orchard_nav_add_cyclone_program(orchard_nav_test_foreign_controller SOURCES foreign_controller.c
                                TYPES orchard_nav_test_interop_types)
orchard_nav_add_program_test(test_interop_node_swap node_swap_test.cpp TIMEOUT 60 PATHS
  FOREIGN_CONTROLLER_PATH=orchard_nav_test_foreign_controller SIM_PATH=orchard_nav_sim_node)

# 6. A mission from volatile Cyclone DDS writers (as `ros2 topic pub`) moves our sim through our
# track_controller: the subscriptions of /waypoints and /waypoint_speeds hear volatile writers.
if(TARGET orchard_nav_track_controller)
  orchard_nav_add_cyclone_program(orchard_nav_test_volatile_mission SOURCES volatile_mission.c
                                  TYPES orchard_nav_test_interop_types)
  orchard_nav_add_program_test(test_interop_volatile_mission volatile_mission_test.cpp TIMEOUT 90 PATHS
    VOLATILE_MISSION_PATH=orchard_nav_test_volatile_mission SIM_PATH=orchard_nav_sim_node
    TRACK_CONTROLLER_PATH=orchard_nav_track_controller)
endif()

# 7. Late joiners from Cyclone DDS: /rosout records logged before the reader started, and the
# sim's /tf_static.
orchard_nav_add_cyclone_program(orchard_nav_test_late_reader SOURCES late_reader.c
                                TYPES orchard_nav_test_interop_types)
orchard_nav_add_program_test(test_interop_late_joiner late_joiner_test.cpp TIMEOUT 60 PATHS
  LATE_READER_PATH=orchard_nav_test_late_reader SIM_PATH=orchard_nav_sim_node)
