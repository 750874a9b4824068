# Curvature-constrained track controller core (no DDS inside).
add_library(orchard_nav_controller STATIC
  parameter_schema.cpp
  parameters.cpp
  mission.cpp
  plan_waypoints.cpp
  feasibility.cpp
  route.cpp
  track_controller.cpp
  patterns.cpp)
target_include_directories(orchard_nav_controller PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_controller
  PUBLIC orchard_nav_geometry orchard_nav_parameter_schema
  PRIVATE orchard_nav_warnings)
