# Parameters of the sim node (orchard_nav_sim), with their defaults. The node is the /clock
# source: it never uses use_sim_time itself (use_sim_time: true is rejected). The world, the
# vehicle, LiDAR and localisation models come from world_file (see
# src/components/sim_world_file.hpp); every stamp is sim time. Topics and QoS:
# include/orchard_nav/components/sim_component.hpp.
sim:
  ros__parameters:
    world_file: ""            # scenario/world YAML with 'world:' and/or 'sim:' sections; "" = the sim core's default orchard (2 rows, 4.5 m apart)
    seed: 1                   # seed of the noise streams: localisation, LiDAR range noise, track slip [-], >= 0
    world_seed: 1             # seed of the world: tree jitter, missing plants, ground waves [-], >= 0
    real_time_factor: 1.0     # sim seconds per wall second; > 1 runs faster than real time (slower if the CPU cannot keep up) [-], [0.01, 100]
    physics_dt: 0.01          # sim time advanced per physics step [s], [0.001, 0.1]
    lidar_columns: 1024       # LiDAR azimuth samples per turn (64 beams, 10 Hz): 1024 or 2048
    lidar_enabled: true       # publish ouster/points; false makes runs much faster (no ray casting)
    odom_rate_hz: 50.0        # odom, /tf and sim/ground_truth rate in sim time, at most one per physics step [Hz], [1, 1000]
    clock_rate_hz: 100.0      # /clock rate in sim time, at most one per physics step [Hz], [1, 1000]
    initial_pose: [0.0, 0.0, 0.0]  # initial base_link [x m, y m, yaw rad] in odom (= world), 3 finite numbers
    cmd_timeout: 0.5          # sim seconds without a valid cmd_vel before the command is zeroed (chassis watchdog) [s], [0.001, 60]
