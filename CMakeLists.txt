cmake_minimum_required(VERSION 3.22)
project(orchard_nav VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the benchmarks and the scenario runner are meant to be run as built.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ORCHARD_NAV_BUILD_TESTS "Build unit, integration and interop tests" ON)
option(ORCHARD_NAV_BUILD_BENCHMARKS "Build the benchmark programs" ON)

# Warnings apply to our own targets only (see orchard_nav_warnings), never to generated code.
add_library(orchard_nav_warnings INTERFACE)
target_compile_options(orchard_nav_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

include(GNUInstallDirs)
if(ORCHARD_NAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(ORCHARD_NAV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Core libraries (no DDS inside), then the middleware layer, components and apps.
# Each part lives in src/<part>/ with its tests in test/<part>/.
# A subset can be chosen with -DORCHARD_NAV_PARTS="geometry;msgs;ros" (not cached otherwise, so a
# new part is picked up by existing build trees).
set(ORCHARD_NAV_ALL_PARTS geometry parameters controller planner perception sim evaluation mcap
                          msgs ros components runner closed_loop apps bridge interop reliability
                          project security)
if(NOT ORCHARD_NAV_PARTS)
  set(ORCHARD_NAV_PARTS ${ORCHARD_NAV_ALL_PARTS})
endif()
# Every core's parameters are rows of the schema type in `parameters`, so a subset that names a
# core without it (an older build script, a hand-made list) gets it too.
if(NOT "parameters" IN_LIST ORCHARD_NAV_PARTS)
  list(PREPEND ORCHARD_NAV_PARTS parameters)
endif()
foreach(part IN LISTS ORCHARD_NAV_PARTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${part}/CMakeLists.txt)
    add_subdirectory(src/${part})
  endif()
endforeach()

# The layering rule (docs/design.md section 3, docs/development.md): every library under src/
# except these DDS layers is a core library, and a core library that reaches DDS through its
# link closure stops the configure.
include(cmake/layering.cmake)
orchard_nav_check_layering(
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  DDS_LAYERS orchard_nav_msgs orchard_nav_ros orchard_nav_components orchard_nav_runner
             orchard_nav_bridge_server
  FORBIDDEN orchard_nav_msgs orchard_nav_ros orchard_nav_components orchard_nav_runner
            orchard_nav_bridge_server fastrtps fastcdr)

if(ORCHARD_NAV_BUILD_TESTS)
  # Tests independent of the developer's shell (ROS_DOMAIN_ID and friends).
  include(cmake/test_environment.cmake)
  foreach(part IN LISTS ORCHARD_NAV_PARTS)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/${part}/CMakeLists.txt)
      add_subdirectory(test/${part})
      orchard_nav_isolate_test_executables(test/${part})
    endif()
  endforeach()
endif()
if(ORCHARD_NAV_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
