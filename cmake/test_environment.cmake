# Tests independent of the shell that runs them (test/ros/test_environment.hpp): every
# GoogleTest executable under test/ links test_environment.cpp, whose static initializer clears
# the ROS_*, RMW_*, RCUTILS_*, FASTRTPS_*, FASTDDS_*, CYCLONEDDS_* and ORCHARD_NAV_* variables
# and leases the process's ROS_DOMAIN_ID; it is linked into every GoogleTest target of the test
# directories after they are all defined, so a new test is covered without anyone asking for
# it. A script test (add_test) that starts nodes calls orchard_nav_isolate_script_test().

# The variables CTest unsets for a script test (it cannot match a prefix, so they are named).
set(orchard_nav_shell_variables
  ROS_DOMAIN_ID ROS_LOCALHOST_ONLY ROS_AUTOMATIC_DISCOVERY_RANGE ROS_STATIC_PEERS
  ROS_DISCOVERY_SERVER ROS_SUPER_CLIENT ROS_SECURITY_ENABLE ROS_SECURITY_STRATEGY
  ROS_SECURITY_KEYSTORE ROS_SECURITY_ENCLAVE_OVERRIDE ROS_LOG_DIR ROS_HOME
  RMW_IMPLEMENTATION RMW_FASTRTPS_USE_QOS_FROM_XML RMW_FASTRTPS_PUBLICATION_MODE
  RCUTILS_CONSOLE_OUTPUT_FORMAT RCUTILS_COLORIZED_OUTPUT RCUTILS_LOGGING_USE_STDOUT
  RCUTILS_LOGGING_BUFFERED_STREAM FASTRTPS_DEFAULT_PROFILES_FILE FASTDDS_DEFAULT_PROFILES_FILE
  FASTDDS_ENVIRONMENT_FILE FASTDDS_BUILTIN_TRANSPORTS SKIP_DEFAULT_XML CYCLONEDDS_URI
  ORCHARD_NAV_SHM ORCHARD_NAV_USE_SIM_TIME ORCHARD_NAV_PARAMS_FILE ORCHARD_NAV_ROS_ARGS)

add_library(orchard_nav_test_environment OBJECT ${PROJECT_SOURCE_DIR}/test/ros/test_environment.cpp)
target_include_directories(orchard_nav_test_environment PUBLIC ${PROJECT_SOURCE_DIR}/test/ros)
target_link_libraries(orchard_nav_test_environment PRIVATE orchard_nav_warnings)

# Links the static initializer into every GoogleTest executable of `dir` and its subdirectories.
function(orchard_nav_isolate_test_executables dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    get_target_property(libs ${target} LINK_LIBRARIES)
    if(type STREQUAL "EXECUTABLE" AND libs AND "GTest::gtest_main" IN_LIST libs)
      target_link_libraries(${target} PRIVATE orchard_nav_test_environment)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    orchard_nav_isolate_test_executables(${subdir})
  endforeach()
endfunction()

# Unsets the shell's variables for a script test that starts nodes (call it in the directory
# of the test, after its ENVIRONMENT is set; the variables that ENVIRONMENT names stay).
function(orchard_nav_isolate_script_test test)
  get_test_property(${test} ENVIRONMENT own_env)
  set(unset "")
  foreach(name IN LISTS orchard_nav_shell_variables)
    if(NOT own_env MATCHES "(^|;)${name}=")
      list(APPEND unset "${name}=unset:")
    endif()
  endforeach()
  set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT_MODIFICATION ${unset})
endfunction()
