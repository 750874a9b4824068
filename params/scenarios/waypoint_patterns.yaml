# The experiment (Section 3 and Table 2) of "Curvature-Constrained Motion Planning Method for
# Differential-Drive Mobile Robot Platforms" (Krecht & Ballagi, Appl. Sci. 2026):
# straight, curved and zig-zag waypoint patterns x 2.0 / 1.0 / 0.5 m spacing x the three
# controllers, the controller driving the waypoints directly (no planner, no LiDAR) on open
# ground -> closest-approach waypoint error MAE / RMSE / max and kappa max of the executed
# trajectory beside the paper's values. Keys: docs/scenarios.md.
kind: waypoint_patterns
name: waypoint_patterns
trials: 1                      # runs per combination (the paper reports one run per row)
seeds: 1
world_seed: 1
real_time_factor: 8.0          # no LiDAR: the sim runs far faster than real time
timeout: 180.0                 # sim seconds per run (the P2P laws align at v_align = 0.25 m/s after each
                               # zig-zag corner: 2.0 m spacing took 106 s in `orchard_nav demo`)
goal_tolerance: 0.3            # [m]
obstacle_source: oracle        # no perception runs in this experiment (nothing is published)
robot: {length: 1.0, width: 0.75}
patterns:
  names: [straight, curved, zigzag]          # controller/patterns.hpp geometry
  spacings: [2.0, 1.0, 0.5]                  # [m]: sparse, medium, dense
  controllers: [clipped_p2p, unclipped_p2p, pure_pursuit]
  speed: 0.6                                 # waypoint speed [m/s]
world:                         # open, flat field: no trees
  rows: {count: 0}
  ground: {slope_x: 0.0, amplitude: 0.0}
evaluation:
  kappa_max: 10.0              # check: clipped_p2p never exceeds kappa max = 1 / R_min [rad/m]
nodes:
  sim: {}
  track_controller: {}
