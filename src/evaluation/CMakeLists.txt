# Trial metrics (both papers), aggregation and report output; no DDS inside.
add_library(orchard_nav_evaluation STATIC
  avoidance_metrics.cpp
  avoidance_span.cpp
  clearance.cpp
  gnuplot_plots.cpp
  path_errors.cpp
  paper_values.cpp
  polyline.cpp
  report_tables.cpp
  statistics.cpp
  trajectory.cpp
  waypoint_metrics.cpp
  waypoint_tables.cpp)
target_include_directories(orchard_nav_evaluation PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_evaluation
  PUBLIC orchard_nav_geometry
  PRIVATE orchard_nav_warnings)
