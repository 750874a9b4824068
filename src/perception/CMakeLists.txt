# orchard_nav_perception: PointCloud2 -> obstacle points in odom. PCL is a PRIVATE dependency:
# it appears only in src/perception/*.cpp, never in include/orchard_nav/perception/.
find_package(PCL 1.10 REQUIRED COMPONENTS common filters)

add_library(orchard_nav_perception STATIC
  cloud_decoder.cpp
  ground_filter.cpp
  isolated_returns.cpp
  obstacle_pipeline.cpp
  parameter_schema.cpp
  parameters.cpp
  pcl_filters.cpp
  pose_buffer.cpp
  region_filters.cpp)
target_include_directories(orchard_nav_perception PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(orchard_nav_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(orchard_nav_perception PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(orchard_nav_perception
  PUBLIC orchard_nav_geometry orchard_nav_parameter_schema Eigen3::Eigen
  PRIVATE orchard_nav_warnings ${PCL_LIBRARIES})
