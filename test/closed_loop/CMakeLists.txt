# The avoidance experiment through the core libraries without DDS: the scenario's done criteria
# (goal, no collision, paper safety margin, return to the path) must hold, trial by trial.
add_test(NAME closed_loop_ci_smoke
         COMMAND orchard_nav_closed_loop_tool ${PROJECT_SOURCE_DIR}/params/scenarios/ci_smoke.yaml)
set_tests_properties(closed_loop_ci_smoke PROPERTIES LABELS closed_loop TIMEOUT 600)
