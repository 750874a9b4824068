# The stack's core libraries in one closed loop without DDS (closed_loop.hpp): a library for the
# tests and the orchard_nav_closed_loop tool, which runs an orchard_avoidance scenario file.
add_library(orchard_nav_closed_loop STATIC closed_loop.cpp scenario_config.cpp)
target_include_directories(orchard_nav_closed_loop PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_closed_loop
  PUBLIC orchard_nav_sim orchard_nav_perception orchard_nav_planner orchard_nav_controller
         orchard_nav_scenario
  PRIVATE orchard_nav_warnings)

# The library has the part's name, so the tool's target is orchard_nav_closed_loop_tool.
add_executable(orchard_nav_closed_loop_tool closed_loop_main.cpp)
set_target_properties(orchard_nav_closed_loop_tool PROPERTIES OUTPUT_NAME orchard_nav_closed_loop)
target_link_libraries(orchard_nav_closed_loop_tool PRIVATE orchard_nav_closed_loop
                                                           orchard_nav_evaluation orchard_nav_warnings)
install(TARGETS orchard_nav_closed_loop_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
