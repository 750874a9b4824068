# orchard_nav_soak (issue 8): the load test of perception -> planner -> track_controller as
# separate processes; orchard_nav_closed_loop_soak (issue 19): the avoidance scenario closed
# loop with the sim, back to back. Programs that print figures, not CTests (docs/reliability.md).
if(NOT TARGET orchard_nav_components OR NOT TARGET orchard_nav_perception_node
   OR NOT TARGET orchard_nav_planner_node OR NOT TARGET orchard_nav_track_controller
   OR NOT TARGET orchard_nav_container)
  return()
endif()
add_library(orchard_nav_soak_stats STATIC soak_stats.cpp closed_loop.cpp)
target_include_directories(orchard_nav_soak_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orchard_nav_soak_stats PRIVATE orchard_nav_warnings)

add_executable(orchard_nav_soak soak_main.cpp soak_scan.cpp)
target_include_directories(orchard_nav_soak PRIVATE ${PROJECT_SOURCE_DIR}/src/components
                                                    ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_soak PRIVATE orchard_nav_soak_stats orchard_nav_components
                                               orchard_nav_warnings)
target_compile_definitions(orchard_nav_soak PRIVATE
  PERCEPTION_PATH="$<TARGET_FILE:orchard_nav_perception_node>"
  PLANNER_PATH="$<TARGET_FILE:orchard_nav_planner_node>"
  TRACK_CONTROLLER_PATH="$<TARGET_FILE:orchard_nav_track_controller>"
  CONTAINER_PATH="$<TARGET_FILE:orchard_nav_container>"
  PARAMS_DIR="${PROJECT_SOURCE_DIR}/params")
add_dependencies(orchard_nav_soak orchard_nav_perception_node orchard_nav_planner_node
                 orchard_nav_track_controller orchard_nav_container)

if(TARGET orchard_nav_sim_node AND TARGET orchard_nav_evaluation)
  add_executable(orchard_nav_closed_loop_soak closed_loop_soak_main.cpp)
  target_include_directories(orchard_nav_closed_loop_soak PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(orchard_nav_closed_loop_soak PRIVATE orchard_nav_soak_stats
                        orchard_nav_components orchard_nav_evaluation orchard_nav_warnings)
  target_compile_definitions(orchard_nav_closed_loop_soak PRIVATE
    SIM_PATH="$<TARGET_FILE:orchard_nav_sim_node>"
    PERCEPTION_PATH="$<TARGET_FILE:orchard_nav_perception_node>"
    PLANNER_PATH="$<TARGET_FILE:orchard_nav_planner_node>"
    TRACK_CONTROLLER_PATH="$<TARGET_FILE:orchard_nav_track_controller>"
    CLOSED_LOOP_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/closed_loop_world.yaml"
    PARAMS_DIR="${PROJECT_SOURCE_DIR}/params")
  add_dependencies(orchard_nav_closed_loop_soak orchard_nav_sim_node orchard_nav_perception_node
                   orchard_nav_planner_node orchard_nav_track_controller)
endif()
