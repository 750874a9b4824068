# orchard_nav_soak (issue 8): the load test of perception -> planner -> track_controller as
# separate processes; a program that prints figures, not a CTest (see docs/reliability.md).
if(NOT TARGET orchard_nav_components OR NOT TARGET orchard_nav_perception_node
   OR NOT TARGET orchard_nav_planner_node OR NOT TARGET orchard_nav_track_controller)
  return()
endif()
add_executable(orchard_nav_soak soak_main.cpp soak_scan.cpp soak_stats.cpp)
target_include_directories(orchard_nav_soak PRIVATE ${PROJECT_SOURCE_DIR}/src/components
                                                    ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_soak PRIVATE orchard_nav_components orchard_nav_warnings)
target_compile_definitions(orchard_nav_soak PRIVATE
  PERCEPTION_PATH="$<TARGET_FILE:orchard_nav_perception_node>"
  PLANNER_PATH="$<TARGET_FILE:orchard_nav_planner_node>"
  TRACK_CONTROLLER_PATH="$<TARGET_FILE:orchard_nav_track_controller>"
  PARAMS_DIR="${PROJECT_SOURCE_DIR}/params")
add_dependencies(orchard_nav_soak orchard_nav_perception_node orchard_nav_planner_node
                 orchard_nav_track_controller)
