# Perception benchmark program (not a test): decode + pipeline on 64 x 2048 Ouster frames.
add_executable(bench_perception_pipeline bench_pipeline.cpp)
target_include_directories(bench_perception_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/test/perception)
target_link_libraries(bench_perception_pipeline PRIVATE orchard_nav_perception orchard_nav_warnings)
