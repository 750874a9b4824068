# Cyclone DDS test programs: the types they need, the programs themselves, and the GoogleTests that
# start them (with our nodes).

# orchard_nav_add_cyclone_types(<target> TYPES pkg/msg/Name ...)
#
# A static library <target> holding Cyclone DDS C types for the given ROS messages, made from
# orchard_nav_msggen's --dds-names IDL (ROS 2 wire names, e.g. geometry_msgs::msg::dds_::Twist_)
# with Cyclone's idlc. List every type a listed type includes: idlc compiles one file at a time
# and the generated headers include one another as "pkg/msg/Name.h", so each goes into a folder
# that mirrors pkg/msg. The IDL is written at build time into the current binary dir (never
# committed). Requires CycloneDDS::ddsc and CYCLONE_IDLC (find them before calling).
function(orchard_nav_add_cyclone_types target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "TYPES")
  if(NOT arg_TYPES)
    message(FATAL_ERROR "orchard_nav_add_cyclone_types(${target}): TYPES is empty")
  endif()
  set(idl_dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_idl)
  set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_gen)
  set(idl_stamp ${idl_dir}/.stamp)
  add_custom_command(
    OUTPUT ${idl_stamp}
    COMMAND orchard_nav_msggen --dds-names ${idl_dir}
    COMMAND ${CMAKE_COMMAND} -E touch ${idl_stamp}
    DEPENDS orchard_nav_msggen
    COMMENT "Generating dds_-named IDL for ${target}")
  set(sources "")
  foreach(type IN LISTS arg_TYPES)
    add_custom_command(
      OUTPUT ${gen_dir}/${type}.c ${gen_dir}/${type}.h
      COMMAND ${CYCLONE_IDLC} -l c -Wno-implicit-extensibility -I ${idl_dir} -b ${idl_dir}
              -o ${gen_dir} ${idl_dir}/${type}.idl
      DEPENDS ${idl_stamp}
      COMMENT "idlc ${type} (${target})")
    list(APPEND sources ${gen_dir}/${type}.c)
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${gen_dir})
  target_link_libraries(${target} PUBLIC CycloneDDS::ddsc)
  target_compile_options(${target} PRIVATE -w)  # generated code
endfunction()

# orchard_nav_add_cyclone_program(<target> SOURCES file.c ... TYPES <types library>)
#
# A C99 test program against the Cyclone DDS C API only (a "someone else's node" in the tests),
# with test/ros/cyclone/cyclone_program.h on its include path and the Cyclone types library
# made by orchard_nav_add_cyclone_types.
function(orchard_nav_add_cyclone_program target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TYPES" "SOURCES")
  if(NOT arg_SOURCES OR NOT arg_TYPES)
    message(FATAL_ERROR "orchard_nav_add_cyclone_program(${target}): SOURCES and TYPES are required")
  endif()
  add_executable(${target} ${arg_SOURCES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/test/ros/cyclone)
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  target_link_libraries(${target} PRIVATE ${arg_TYPES} orchard_nav_warnings m)
endfunction()

# orchard_nav_add_program_test(<target> <source> TIMEOUT <s> PATHS NAME=<executable target> ...)
# A GoogleTest that starts executables (our nodes, the Cyclone programs): each NAME is defined
# as the path of its target's file and the target built first; the shipped params/ is PARAMS_DIR.
function(orchard_nav_add_program_test target source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "TIMEOUT" "PATHS")
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/test/ros)
  target_link_libraries(${target} PRIVATE orchard_nav_ros orchard_nav_warnings GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE PARAMS_DIR="${PROJECT_SOURCE_DIR}/params")
  foreach(path IN LISTS arg_PATHS)
    string(REPLACE "=" ";" name_and_target ${path})
    list(GET name_and_target 0 name)
    list(GET name_and_target 1 program)
    target_compile_definitions(${target} PRIVATE ${name}="$<TARGET_FILE:${program}>")
    add_dependencies(${target} ${program})
  endforeach()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120
                       PROPERTIES TIMEOUT ${arg_TIMEOUT} LABELS dds)
endfunction()
