# Perception tests: unit tests (GoogleTest), the fuzz-corpus replay (always built, any
# compiler) and, with ORCHARD_NAV_BUILD_FUZZERS=ON under clang, the libFuzzer target.
option(ORCHARD_NAV_BUILD_FUZZERS "Build libFuzzer targets (clang only, ASan + UBSan)" OFF)

foreach(topic decoder pose_buffer ground_filter pipeline)
  add_executable(test_perception_${topic} test_${topic}.cpp)
  target_link_libraries(test_perception_${topic}
    PRIVATE orchard_nav_perception orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_perception_${topic} TEST_PREFIX "perception." DISCOVERY_TIMEOUT 120)
endforeach()

# The library's private stages, through their PCL-free internal headers.
add_executable(test_perception_filters test_filters.cpp)
target_include_directories(test_perception_filters PRIVATE ${PROJECT_SOURCE_DIR}/src/perception)
target_link_libraries(test_perception_filters
  PRIVATE orchard_nav_perception orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_perception_filters TEST_PREFIX "perception." DISCOVERY_TIMEOUT 120)

# Replays every file of corpus/ through the fuzz target's LLVMFuzzerTestOneInput.
add_executable(test_perception_fuzz_replay
  fuzz/fuzz_cloud_decoder.cpp fuzz/replay_main.cpp fuzz/cloud_fuzz_input.cpp)
target_link_libraries(test_perception_fuzz_replay PRIVATE orchard_nav_perception orchard_nav_warnings)
add_test(NAME perception_fuzz_corpus_replay
         COMMAND test_perception_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# Writes the hand-made seeds (run by hand when the input format changes).
add_executable(perception_write_seed_corpus EXCLUDE_FROM_ALL
  fuzz/write_seed_corpus.cpp fuzz/cloud_fuzz_input.cpp)
target_link_libraries(perception_write_seed_corpus PRIVATE orchard_nav_geometry Eigen3::Eigen
                      orchard_nav_warnings)

if(ORCHARD_NAV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "ORCHARD_NAV_BUILD_FUZZERS needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++); "
                    "the perception fuzzer is not built with ${CMAKE_CXX_COMPILER_ID}")
  else()
    # The decoder source is compiled into the target itself so that it carries the coverage
    # and sanitizer instrumentation (the library proper is built without it).
    add_executable(fuzz_perception_cloud_decoder
      fuzz/fuzz_cloud_decoder.cpp fuzz/cloud_fuzz_input.cpp
      ${PROJECT_SOURCE_DIR}/src/perception/cloud_decoder.cpp)
    target_include_directories(fuzz_perception_cloud_decoder PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(fuzz_perception_cloud_decoder PRIVATE orchard_nav_geometry
                          orchard_nav_warnings)
    set(_sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
    target_compile_options(fuzz_perception_cloud_decoder PRIVATE ${_sanitizers} -g -O1
                           -fno-omit-frame-pointer)
    target_link_options(fuzz_perception_cloud_decoder PRIVATE ${_sanitizers})
  endif()
endif()
