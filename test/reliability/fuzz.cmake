# Fuzz targets of the wire -> core conversions of every node and of the parameter-file loader.
# Each target's corpus (corpus/<target>/, grown by scripts/fuzz.sh from the seeds of
# reliability_write_seed_corpus) is replayed by a CTest with any compiler; the libFuzzer
# executables fuzz_reliability_<target> are built only with ORCHARD_NAV_BUILD_FUZZERS=ON under
# clang (scripts/fuzz.sh configures such a build with ASan + UBSan on every library).
option(ORCHARD_NAV_BUILD_FUZZERS "Build libFuzzer targets (clang only, ASan + UBSan)" OFF)
if(NOT TARGET orchard_nav_components OR NOT TARGET orchard_nav_controller
   OR NOT TARGET orchard_nav_planner OR NOT TARGET orchard_nav_perception
   OR NOT TARGET orchard_nav_sim)
  message(STATUS "components or a core library not built: reliability fuzz targets skipped")
  return()
endif()

set(reliability_fuzz_targets track_controller_conversions planner_conversions
                             perception_conversions message_conversions parameter_file)
set(reliability_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)

function(reliability_fuzz_libraries target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/components
                                               ${reliability_fuzz_dir})
  target_link_libraries(${target} PRIVATE orchard_nav_components orchard_nav_warnings)
endfunction()

foreach(name IN LISTS reliability_fuzz_targets)
  # Replays corpus/<name> through the target's LLVMFuzzerTestOneInput (no libFuzzer).
  add_executable(test_reliability_fuzz_replay_${name}
    ${reliability_fuzz_dir}/fuzz_${name}.cpp ${reliability_fuzz_dir}/fuzz_check.cpp
    ${PROJECT_SOURCE_DIR}/test/perception/fuzz/replay_main.cpp)
  reliability_fuzz_libraries(test_reliability_fuzz_replay_${name})
  add_test(NAME reliability_fuzz_corpus_replay_${name}
           COMMAND test_reliability_fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(reliability_fuzz_corpus_replay_${name} PROPERTIES TIMEOUT 60
                                                                         LABELS reliability)
endforeach()

# Writes the hand-made seeds (run by hand, or by scripts/fuzz.sh --seed).
add_executable(reliability_write_seed_corpus EXCLUDE_FROM_ALL
  ${reliability_fuzz_dir}/write_seed_corpus.cpp)
reliability_fuzz_libraries(reliability_write_seed_corpus)

if(ORCHARD_NAV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "ORCHARD_NAV_BUILD_FUZZERS needs clang: the reliability fuzzers are not "
                    "built with ${CMAKE_CXX_COMPILER_ID}")
  else()
    foreach(name IN LISTS reliability_fuzz_targets)
      add_executable(fuzz_reliability_${name}
        ${reliability_fuzz_dir}/fuzz_${name}.cpp ${reliability_fuzz_dir}/fuzz_check.cpp)
      reliability_fuzz_libraries(fuzz_reliability_${name})
      set(_sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
      target_compile_options(fuzz_reliability_${name} PRIVATE ${_sanitizers} -g -O1
                             -fno-omit-frame-pointer)
      target_link_options(fuzz_reliability_${name} PRIVATE ${_sanitizers})
    endforeach()
  endif()
endif()
