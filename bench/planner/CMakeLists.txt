# Replanning benchmark of the Smooth-Planner core (not a test).
add_executable(bench_planner_replan bench_replan.cpp)
target_include_directories(bench_planner_replan PRIVATE ${PROJECT_SOURCE_DIR}/test/planner)
target_link_libraries(bench_planner_replan PRIVATE orchard_nav_planner orchard_nav_warnings
                                                   benchmark::benchmark)
