# Runs `orchard_nav run bad_node_overrides.yaml --out OUT` and checks that it refuses the
# scenario before starting anything: a non-zero exit, each bad override named with its key path,
# and no trial folder or report written.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${ORCHARD_NAV} run ${SCENARIO} --out ${OUT} RESULT_VARIABLE rc
                OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr TIMEOUT 60)
message(STATUS "orchard_nav run exit status ${rc}\n${stdout}\n${stderr}")
if(rc EQUAL 0)
  message(FATAL_ERROR "a scenario with refused node parameters ran (exit status 0)")
endif()
foreach(expected "nodes.perception.crop.max_zz: crop.max_zz is not a parameter of perception"
                 "nodes.track_controller.mode: mode: expected"
                 "variants.slow.nodes.planner.max_speed: max_speed: expected"
                 "nothing was started")
  string(FIND "${stderr}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "stderr lacks '${expected}'")
  endif()
endforeach()
foreach(written report.md trial_01 slow)
  if(EXISTS ${OUT}/${written})
    message(FATAL_ERROR "${OUT}/${written} was written: the run started")
  endif()
endforeach()
