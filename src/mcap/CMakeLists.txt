# MCAP writer (ROS 2 profile) for recording scenario runs; no DDS inside.
find_package(ZLIB REQUIRED)

add_library(orchard_nav_mcap STATIC
  mcap_writer.cpp
  record_encoding.cpp)
target_include_directories(orchard_nav_mcap PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_mcap
  PUBLIC orchard_nav_geometry
  PRIVATE orchard_nav_warnings ZLIB::ZLIB)
