# A scenario whose node parameters the nodes would refuse: a misspelt perception key, a planner
# value out of its range (in a variant) and a string no choice of the controller's mode. The
# runner must name all three and start nothing (test/runner/run_bad_overrides.cmake).
kind: orchard_avoidance
name: bad_node_overrides
trials: 1
task: {start: [0.0, 0.0], length: 12.0, speed: 0.6, spacing: 0.5}
world:
  rows: {count: 2, spacing: 4.5, plant_spacing: 1.5, length: 20.0, start_x: -4.0, first_row_y: -2.25}
nodes:
  perception: {crop.max_zz: 1.1}
  track_controller: {mode: fastest}
variants:
  - name: slow
    nodes:
      planner: {max_speed: -0.5}
