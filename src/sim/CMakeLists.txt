# Simulator core: orchard world, ray casting, Ouster-like LiDAR, tracked vehicle,
# GNSS-RTK/IMU-like localisation, collision and clearance, YAML loading. No DDS inside.
add_library(orchard_nav_sim STATIC
  collision.cpp
  height_field.cpp
  lidar.cpp
  localisation.cpp
  real_time_pacer.cpp
  shapes.cpp
  sim_yaml.cpp
  simulator.cpp
  spatial_grid.cpp
  tracked_vehicle.cpp
  world.cpp
  world_description.cpp
  yaml_section.cpp
)
target_include_directories(orchard_nav_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_sim
  PUBLIC orchard_nav_geometry Eigen3::Eigen yaml-cpp
  PRIVATE orchard_nav_warnings)
