# The field experiment ("Results") of "Smooth-Planner: a robust gradient-based local trajectory
# planning method for non-holonomic orchard robots": a straight task path down the alley of a 4.5 m
# orchard row at 0.6 m/s with one obstacle on the path, N = 10 trials with different noise seeds
# in the same orchard -> the paper's Table 1 (mean ± std), Figs. 6-8.
# Run: orchard_nav run params/scenarios/orchard_avoidance.yaml [--trials N] [--out DIR]
# Every key is documented in docs/scenarios.md; unknown keys and wrong types are errors.
kind: orchard_avoidance        # orchard_avoidance | waypoint_patterns
name: orchard_avoidance        # report title; default: the file name
trials: 10                     # paper Table 1: N = 10
seeds: 1                       # noise seed of trial k is 1 + k (or a list: [11, 12, ...])
world_seed: 1                  # the same orchard in every trial ("identical conditions")
real_time_factor: 2.0          # sim seconds per wall second (the LiDAR ray casting limits it)
timeout: 90.0                  # sim seconds per trial (the 20 m path takes ~35 s at 0.6 m/s)
startup_timeout: 30.0          # wall seconds until the sim's first ground-truth sample
goal_tolerance: 0.3            # goal reached within this distance of the path end, at rest [m]
obstacle_source: auto          # perception | oracle | auto (perception when it is built)
robot:                         # footprint L x W: to the sim's vehicle, the planner and the metrics
  length: 1.0                  # [m]
  width: 0.75                  # [m]
task:                          # straight task path along +x, published latched on /plan
  start: [0.0, 0.0]            # [m]; the robot starts here heading +x (alley centre line y = 0)
  length: 20.0                 # [m]
  speed: 0.6                   # [m/s] (paper: constant 0.6 m/s)
  spacing: 0.5                 # pose spacing of /plan [m]
# The obstacle (Smooth-Planner gives no size): avoidance runs from x = 4.35 to 8.32 m with the peak
# lateral deviation of 1.32 m in between, so the obstacle sits at x ~ 8 m on the path (the
# 8 m planning horizon sees it from x ~ 0); 0.8 m across (y) and 0.6 m deep, a bin-sized box.
# With the planner's d_safe = 0.725 m the centre must pass at >= 0.4 + 0.725 = 1.13 m (1.16 m
# with the LiDAR's range noise on the box face) and, for the paper's 0.9 m margin, at most
# 1.35 m: a 1.0 m wide box would need >= 1.28 m and leaves no room for tracking error.
world:                         # the sim's world (sim/sim_yaml.hpp; test/sim/data/world_defaults.yaml)
  rows:
    count: 2                   # the two rows bounding the alley, at y = -2.25 and +2.25
    spacing: 4.5               # [m] (paper)
    plant_spacing: 1.5         # [m] (paper)
    length: 32.0               # [m]
    start_x: -6.0              # [m]
    first_row_y: -2.25         # [m]
  trees:                       # canopies start above the robot (< 1 m tall), as in rows kept
    trunk_height: 1.3          # passable for machines; the default 0.7 m bottom hangs into the
    trunk_height_jitter: 0.1   # alley below the 0.9 m LiDAR [m]
  boxes:
    - {name: obstacle, x: 8.0, y: 0.0, yaw: 0.0, length: 0.6, width: 0.8, height: 1.0}
sim: {}                        # the sim's vehicle / lidar / localisation models (defaults)
evaluation:
  deviation_threshold: 0.05    # |e| above which the robot is avoiding [m]
  merge_gap: 1.0               # excursions closer than this in time are one manoeuvre [s]
  min_safety_margin: 0.9       # check: 2.25 m - max|e| >= this in every trial [m]
  return_tolerance: 0.1        # check: max|e| after the manoeuvre <= this [m]
nodes:                         # parameter overrides per node (over params/<node>.yaml)
  sim: {}
  perception:
    crop.max_z: 1.1            # obstacles up to robot height + margin [m in base_link]: below
                               # the canopies (>= 1.2 m), above the 1.0 m box
  planner: {}
  track_controller: {}         # follows /local_plan with Pure Pursuit, L = 0.8 m (local_plan_mode)
variants:                      # Table 1 for both trackers of /local_plan (docs/planner_extensions.md)
  - name: pure_pursuit         # the default local_plan_mode: Pure Pursuit, L = 0.8 m
    nodes: {}
  - name: clipped_p2p          # the controller paper's clipped P2P law, aimed 0.3 m ahead on the plan
    checked: false             # outside the done criteria: its margin is 0.873 ± 0.028 m, 9 of 10
    nodes:                     # trials below 0.90 (docs/planner_extensions.md)
      track_controller: {local_plan_mode: clipped_p2p, local_plan_aim_distance: 0.3}
recording:
  lidar_every: 10              # record /ouster/points at 1 Hz (3 MB per scan); all else in full
