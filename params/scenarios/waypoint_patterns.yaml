# The experiment (Section 3 and Table 2) of "Curvature-Constrained Motion Planning Method for
# Differential-Drive Mobile Robot Platforms" (Krecht & Ballagi, Appl. Sci. 2026):
# straight, curved and zig-zag waypoint patterns x 2.0 / 1.0 / 0.5 m spacing x the three
# controllers, the controller driving the waypoints directly (no planner, no LiDAR) on open
# ground -> closest-approach waypoint error MAE / RMSE / max (headline: to the continuous
# trajectory; the paper's formula on 0.2 s samples beside it) and kappa max of the executed
# trajectory beside the paper's values, under each of patterns.conditions (81 runs, about 25 min
# on 2 cores). Keys: docs/scenarios.md; metrics: docs/metrics.md.
kind: waypoint_patterns
name: waypoint_patterns
trials: 1                      # runs per combination (the paper reports one run per row)
seeds: 1
world_seed: 1
real_time_factor: 2.0          # no LiDAR, so the sim could run faster, but the controller is a
                               # separate process on wall time: at 8 the same seed three times
                               # gave Curved-Medium unclipped MAE 0.088 +- 0.080 m on a loaded
                               # 2-core host, at 1 0.036 +- 0.003 m (docs/metrics.md)
timeout: 300.0                 # sim seconds per run: the longest, zig-zag 0.5 m clipped at kappa max 2.5,
                               # loops at each of its 5 corners (R_min 0.4 m at v_align 0.25 m/s, about
                               # 27 s a corner): 157 s measured for its 12 m; the rest finish in 20-60 s
goal_tolerance: 0.3            # [m]
obstacle_source: oracle        # no perception runs in this experiment (nothing is published)
robot: {length: 1.0, width: 0.75}
patterns:
  names: [straight, curved, zigzag]          # controller/patterns.hpp geometry
  spacings: [2.0, 1.0, 0.5]                  # [m]: sparse, medium, dense
  controllers: [clipped_p2p, unclipped_p2p, pure_pursuit]
  speed: 0.6                                 # waypoint speed [m/s]
  conditions:                                # the whole matrix once per entry; the first is the headline
    - {name: paper, localisation_profile: rtk, min_turning_radius: 0.10}        # the paper's RTK fix and Table 1 kappa max 10 rad/m
    - {name: gnss_noise, localisation_profile: gnss, min_turning_radius: 0.10}  # the sim's default 1 cm GNSS-like noise
    - {name: vehicle_limit, localisation_profile: rtk, min_turning_radius: 0.40} # kappa max 2.5 rad/m = the sim vehicle's 1.5 rad/s at 0.6 m/s: the clip binds
world:                         # open, flat field: no trees
  rows: {count: 0}
  ground: {slope_x: 0.0, amplitude: 0.0}
evaluation:
  kappa_max: 10.0              # check: clipped_p2p never exceeds kappa max = 1 / R_min [rad/m]
nodes:
  sim: {}
  # Tangent blending off: the paper names its 0.8 m radius but not its equation, and ours (the
  # aim point slid BACK along the tangent, controller/parameters.hpp) still misses waypoints in
  # the sim: with it (Goto only) Curved-Medium clipped P2P looped once (29.4 s run, 20.0 s
  # without), MAE 0.0184 m, kappa max 2.88 rad/m; without: 0.0118 m, 0.29 rad/m (docs/metrics.md).
  track_controller: {tangent_blending_radius: 0.0}
