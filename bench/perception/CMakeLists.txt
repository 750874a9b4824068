# Perception benchmark program (not a test): decode + pipeline on 64 x 2048 frames, synthetic
# or (when the sim part is built) from the simulator core, without DDS.
add_executable(bench_perception_pipeline bench_pipeline.cpp)
target_include_directories(bench_perception_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/test/perception)
target_link_libraries(bench_perception_pipeline PRIVATE orchard_nav_perception orchard_nav_warnings)
if(TARGET orchard_nav_sim)
  target_sources(bench_perception_pipeline PRIVATE sim_frames.cpp)
  target_compile_definitions(bench_perception_pipeline PRIVATE ORCHARD_NAV_BENCH_WITH_SIM
    ORCHARD_NAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_perception_pipeline PRIVATE orchard_nav_sim)
endif()
