# A project shaped like orchard_nav's for the layering check (test/project/CMakeLists.txt).
cmake_minimum_required(VERSION 3.22)
project(layering_fixture LANGUAGES C)
include(${ORCHARD_NAV_LAYERING})
add_subdirectory(src)
orchard_nav_check_layering(SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
                           DDS_LAYERS fixture_ros
                           FORBIDDEN fixture_ros fastrtps)
