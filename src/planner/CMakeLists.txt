# Smooth-Planner core library (no DDS): B-spline, fused OctoMap, front-end (k-d tree, A*), cost terms,
# L-BFGS optimiser and the LocalPlanner cycle.
find_package(octomap REQUIRED)

add_library(orchard_nav_planner STATIC
  bspline_fit.cpp
  clearance_cost.cpp
  collision_check.cpp
  cost_terms.cpp
  front_end.cpp
  fused_obstacle_map.cpp
  grid_astar.cpp
  hot_start.cpp
  inflated_occupancy.cpp
  local_planner.cpp
  obstacle_index.cpp
  parameter_schema.cpp
  parameters.cpp
  reference_trajectory.cpp
  replan_steps.cpp
  trajectory_optimizer.cpp
  trajectory_output.cpp
  uniform_bspline.cpp)
target_include_directories(orchard_nav_planner PUBLIC ${PROJECT_SOURCE_DIR}/include)
# OctoMap, nanoflann and LBFGS++ stay private: no public header includes them.
target_include_directories(orchard_nav_planner SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(orchard_nav_planner
  PUBLIC orchard_nav_geometry orchard_nav_parameter_schema Eigen3::Eigen
  PRIVATE orchard_nav_warnings ${OCTOMAP_LIBRARIES})
