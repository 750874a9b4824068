# What DDS-Security costs: latency of a 64 x 2048 cloud and of /cmd_vel between two processes'
# worth of participants, unsecured vs secured (SROS2 governance: payloads encrypted, messages
# signed). Run: build/bench/security/bench_dds_security_latency (makes its own keystore).
add_executable(bench_dds_security_latency dds_security_latency.cpp)
target_link_libraries(bench_dds_security_latency PRIVATE orchard_nav_ros orchard_nav_warnings)
target_compile_definitions(bench_dds_security_latency PRIVATE
  SOURCE_DIR="${PROJECT_SOURCE_DIR}")
