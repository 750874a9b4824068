# Google Benchmark of TrackController::update() (not registered as a test).
add_executable(bench_controller_update bench_update.cpp)
target_link_libraries(bench_controller_update PRIVATE orchard_nav_controller benchmark::benchmark
                      orchard_nav_warnings)
target_include_directories(bench_controller_update PRIVATE ${PROJECT_SOURCE_DIR}/test/controller)
