# Ablation of the avoidance experiment (docs/planner_extensions.md): the planner as the
# Smooth-Planner paper describes it (paper_pure: every extension off, as params/paper_pure.yaml),
# each extension on alone over it, today's default, and the default with each extension off
# (leave-one-out); 2 trials per row (seeds 1, 2).
# Not part of the main job or CI (26 rows x 2 trials, ~35 min on an idle machine):
#   ROS_DOMAIN_ID=61 orchard_nav run params/scenarios/orchard_avoidance_ablation.yaml --out DIR
# The table "Variants side by side" of DIR/report.md is the ablation. Only the default row is
# checked against the done criteria. Every row but the last two follows /local_plan with Pure
# Pursuit (the main job's tracker), so they differ only in the planner (and control_on_plan);
# the last two follow it with the controller paper's clipped P2P law (aimed along the plan, and
# driven to waypoints taken from it).
kind: orchard_avoidance        # orchard_avoidance | waypoint_patterns
name: orchard_avoidance_ablation
trials: 2                      # per variant
seeds: 1                       # noise seed of trial k is 1 + k (or a list: [11, 12, ...])
world_seed: 1                  # the same orchard in every trial ("identical conditions")
real_time_factor: 2.0          # sim seconds per wall second (the LiDAR ray casting limits it)
timeout: 60.0                  # sim seconds per trial (a run reaching the goal takes ~36 s)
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
variants:                      # docs/scenarios.md; each runs every trial
  - name: paper_pure
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_lambda_path
    checked: false
    nodes:
      planner: {lambda_path: 0.5, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_clearance_margin
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.1, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_rejoin_blend
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: true, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_free_start_acceleration
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: true, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_start_from_previous_plan
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: true, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_start_speed_recovery
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: true, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_start_on_previous_plan
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: true, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_retry_push_anchors
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: true, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_astar_two_tier # a no-op without clearance_margin
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: true, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_astar_side_hysteresis
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: true, brake_before_collision: false}
      track_controller: {control_on_plan: false}
  - name: with_brake_before_collision
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: true}
      track_controller: {control_on_plan: false}
  - name: with_control_on_plan
    checked: false
    nodes:
      planner: {lambda_path: 0.0, clearance_margin: 0.0, rejoin_blend: false, free_start_acceleration: false, start_from_previous_plan: false, start_speed_recovery: false, start_on_previous_plan: false, retry_push_anchors: false, astar_two_tier: false, astar_side_hysteresis: false, brake_before_collision: false}
      track_controller: {control_on_plan: true}
  - name: default                # every extension on (params/planner.yaml, track_controller.yaml)
    nodes: {}
  - name: without_lambda_path
    checked: false
    nodes:
      planner: {lambda_path: 0.0}
  - name: without_clearance_margin
    checked: false
    nodes:
      planner: {clearance_margin: 0.0}
  - name: without_rejoin_blend
    checked: false
    nodes:
      planner: {rejoin_blend: false}
  - name: without_free_start_acceleration
    checked: false
    nodes:
      planner: {free_start_acceleration: false}
  - name: without_start_from_previous_plan
    checked: false
    nodes:
      planner: {start_from_previous_plan: false}
  - name: without_start_speed_recovery
    checked: false
    nodes:
      planner: {start_speed_recovery: false}
  - name: without_start_on_previous_plan
    checked: false
    nodes:
      planner: {start_on_previous_plan: false}
  - name: without_retry_push_anchors
    checked: false
    nodes:
      planner: {retry_push_anchors: false}
  - name: without_astar_two_tier
    checked: false
    nodes:
      planner: {astar_two_tier: false}
  - name: without_astar_side_hysteresis
    checked: false
    nodes:
      planner: {astar_side_hysteresis: false}
  - name: without_brake_before_collision
    checked: false
    nodes:
      planner: {brake_before_collision: false}
  - name: without_control_on_plan
    checked: false
    nodes:
      track_controller: {control_on_plan: false}
  - name: clipped_p2p           # the default planner, /local_plan followed by the paper's clipped P2P law
    checked: false              # aimed at the plan point 0.4 m ahead (local_plan_aim_distance)
    nodes:
      track_controller: {local_plan_mode: clipped_p2p}
  - name: clipped_p2p_waypoints # the same law driven to waypoints every 0.5 m along each plan
    checked: false
    nodes:
      track_controller: {local_plan_mode: clipped_p2p, local_plan_aim_distance: 0.0, local_plan_spacing: 0.5, tangent_blending_radius: 0.0}
recording:
  lidar_every: 10              # record /ouster/points at 1 Hz (3 MB per scan); all else in full
