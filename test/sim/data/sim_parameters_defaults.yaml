# Every simulator parameter with its default value (the test test_sim_yaml checks that this
# file loads to exactly SimulatorParameters{}); a template for params/sim.yaml.
physics_dt: 0.01            # s, vehicle integration step
localisation_rate: 50.0     # Hz, /odom samples
lidar_enabled: true
follow_terrain: true        # base_link z, roll, pitch from the ground
initial_x: 0.0              # m
initial_y: 0.0              # m
initial_yaw: 0.0            # rad
localisation_profile: gnss  # base values of localisation: gnss (these) or rtk
vehicle:
  linear_time_constant: 0.15      # s, first-order lag of v
  angular_time_constant: 0.10     # s, first-order lag of ω
  max_linear_acceleration: 1.0    # m/s²
  max_angular_acceleration: 2.0   # rad/s²
  max_linear_speed: 1.0           # m/s
  max_reverse_speed: 0.5          # m/s
  max_angular_speed: 1.5          # rad/s
  longitudinal_slip: 0.03         # share of track speed lost
  yaw_slip: 0.05                  # share of yaw rate lost
  slip_noise_stddev: 0.0
  slip_noise_correlation_time: 1.0  # s
  lateral_slip_gain: 0.0          # s
  length: 1.2                     # m, footprint L
  width: 0.8                      # m, footprint W
  footprint_offset_x: 0.0         # m
lidar:
  beams: 64
  columns: 1024
  vertical_fov: 0.7853981633974483  # rad (45°)
  rate: 10.0                  # Hz
  min_range: 0.3              # m
  max_range: 100.0            # m
  range_noise_stddev: 0.02    # m
  canopy_penetration_mean: 0.0  # m, 0 = opaque canopies
  mount_x: 0.3                # m, in base_link
  mount_y: 0.0
  mount_z: 0.9
  mount_roll: 0.0             # rad
  mount_pitch: 0.0
  mount_yaw: 0.0
  frame_id: os_sensor
  motion_distortion: false    # true: columns measured over the sweep, stamped at its start
localisation:
  position_stddev: 0.01       # m
  position_bias_stddev: 0.0   # m
  position_bias_correlation_time: 30.0  # s
  yaw_stddev: 0.005           # rad
  linear_velocity_stddev: 0.01   # m/s
  angular_velocity_stddev: 0.005 # rad/s
