# Header-only planar geometry shared by the core libraries.
add_library(orchard_nav_geometry INTERFACE)
target_include_directories(orchard_nav_geometry INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
