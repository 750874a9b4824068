# A bench program (not a test): what a burst of warnings costs a control cycle with /rosout on.
add_executable(bench_ros_rosout_burst rosout_burst_bench.cpp)
target_include_directories(bench_ros_rosout_burst PRIVATE ${PROJECT_SOURCE_DIR}/test/ros)
target_link_libraries(bench_ros_rosout_burst PRIVATE orchard_nav_ros orchard_nav_warnings)
