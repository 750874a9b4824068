# Bench programs of the node executables over DDS (not registered as tests).
if(TARGET orchard_nav_track_controller)
  # The control-cycle gaps of a driving track controller while set_parameters arrives at 50 Hz.
  add_executable(bench_live_tuning bench_live_tuning.cpp)
  target_include_directories(bench_live_tuning PRIVATE ${PROJECT_SOURCE_DIR}/test/components
                             ${PROJECT_SOURCE_DIR}/test/ros)
  target_link_libraries(bench_live_tuning PRIVATE orchard_nav_ros orchard_nav_warnings)
  target_compile_definitions(bench_live_tuning PRIVATE
    TRACK_CONTROLLER_PATH="$<TARGET_FILE:orchard_nav_track_controller>")
  add_dependencies(bench_live_tuning orchard_nav_track_controller)
endif()
