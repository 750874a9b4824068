# Simulator benchmark: time per LiDAR scan (prints figures; not a test).
add_executable(bench_sim_lidar bench_sim_lidar.cpp)
target_include_directories(bench_sim_lidar PRIVATE ${PROJECT_SOURCE_DIR}/test/sim)
target_link_libraries(bench_sim_lidar PRIVATE orchard_nav_sim orchard_nav_warnings)
