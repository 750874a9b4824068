# The world of the closed-loop soak (orchard_nav_closed_loop_soak, docs/reliability.md section 4):
# three tree rows 4.5 m apart (the two alleys centred on y = 0 and y = 4.5), trunks as in
# params/scenarios/orchard_avoidance.yaml (canopies above the robot), and one bin-sized box on
# the centre line of each alley, as the avoidance scenario's. The soak drives a loop: east down
# the alley y = 0, a headland turn around the end of the middle row, west up the alley y = 4.5,
# a headland turn around its start; each half loop is one trial.
world:
  rows:
    count: 3
    spacing: 4.5
    plant_spacing: 1.5
    length: 32.0
    start_x: -6.0
    first_row_y: -2.25
  trees:
    trunk_height: 1.3
    trunk_height_jitter: 0.1
  boxes:
    - {name: obstacle_east, x: 8.0, y: 0.0, yaw: 0.0, length: 0.6, width: 0.8, height: 1.0}
    - {name: obstacle_west, x: 14.0, y: 4.5, yaw: 0.0, length: 0.6, width: 0.8, height: 1.0}
