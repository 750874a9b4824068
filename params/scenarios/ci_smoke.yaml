# CI smoke test of the whole runner: one orchard_avoidance trial on a short row (the obstacle
# 5 m ahead, a 12 m path), quick enough for ctest (test/runner). Keys: docs/scenarios.md.
kind: orchard_avoidance
name: ci_smoke
trials: 1
seeds: 1
world_seed: 1
real_time_factor: 3.0
timeout: 60.0
startup_timeout: 20.0
goal_tolerance: 0.3
obstacle_source: auto
robot: {length: 1.0, width: 0.75}
task: {start: [0.0, 0.0], length: 12.0, speed: 0.6, spacing: 0.5}
world:
  rows: {count: 2, spacing: 4.5, plant_spacing: 1.5, length: 20.0, start_x: -4.0, first_row_y: -2.25}
  # Canopies start above the robot (< 1 m tall), as in rows kept passable for machines: with the
  # sim's default 0.7 m canopy bottom the crowns hang into the alley below the 0.9 m LiDAR.
  trees: {trunk_height: 1.3, trunk_height_jitter: 0.1}
  boxes:
    - {name: obstacle, x: 5.0, y: 0.0, yaw: 0.0, length: 0.6, width: 0.8, height: 1.0}
evaluation: {min_safety_margin: 0.9, return_tolerance: 0.1}
# Obstacles are what the robot can hit: returns up to robot height + margin (1.1 m in base_link),
# below the canopies (>= 1.2 m) and above the 1.0 m box.
# The box sits level with a trunk of each row (trees every 1.5 m from x = -4): the tightest gap
# of the manoeuvre.
nodes:
  perception: {crop.max_z: 1.1}
recording: {lidar_every: 10}
