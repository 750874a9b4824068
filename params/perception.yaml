# Parameters of the perception node (orchard_nav_perception), with their defaults. The pipeline
# values are perception::Parameters 1:1 and pose_buffer.* are perception::PoseBuffer::Parameters
# (include/orchard_nav/perception/parameters.hpp and pose_buffer.hpp have the full meaning, unit
# and valid range of each). Frames follow REP 105: base_link is the robot, odom the output frame.
#
# sensor_frame and mounting.* are set for the simulator (orchard_nav_sim, params/sim.yaml and
# include/orchard_nav/sim/lidar.hpp: clouds in frame os_sensor, LiDAR at (0.3, 0, 0.9) m in
# base_link, level), so that sim + perception work together out of the box; the core defaults are
# noted where they differ. On a real robot, copy the base_link -> os_sensor static transform here.
perception:
  ros__parameters:
    # --- Sensor ---
    sensor_frame: "os_sensor"      # clouds in another frame_id are rejected (wrong_frame); "" = any [core default ""]
    mounting_from_tf_static: false # true: mounting = base_link -> sensor_frame from /tf_static (robot_state_publisher, the sim); clouds wait for it
    mounting:                      # sensor pose in base_link, R = Rz(yaw) Ry(pitch) Rx(roll) as tf2
      x: 0.3                       # forward [m], finite [simulator; core default 0.0]
      y: 0.0                       # left [m], finite
      z: 0.9                       # up [m], finite [simulator; core default 1.0]
      roll: 0.0                    # [rad], [-pi, pi]
      pitch: 0.0                   # [rad], + = nose down, [-pi/2, pi/2]
      yaw: 0.0                     # [rad], [-pi, pi]
    # --- Region of interest in base_link (also the ground grid's extent) ---
    crop:                          # [m], finite, min < max; z must reach the ground where it slopes away
      min_x: -10.0
      max_x: 20.0
      min_y: -10.0
      max_y: 10.0
      min_z: -2.0
      max_z: 3.0
    min_range: 0.3                 # returns closer than this to the sensor are dropped [m], [0, 10]
    self_filter:                   # returns inside this base_link box (the robot) are dropped [m]; all 0 = off
      min_x: -0.6
      max_x: 0.6
      min_y: -0.5
      max_y: 0.5
      min_z: -0.2
      max_z: 1.2
    # --- Ground removal (slope-limited lower envelope on a grid) ---
    ground:
      cell_size: 0.5               # grid cell edge [m], [0.05, 5]
      max_slope: 0.26              # steepest ground slope followed [rad] (15 deg), (0, 1.2]
      obstacle_height: 0.15        # points this far above the ground estimate are obstacles [m], (0, 2]
      rank: 3                      # the k-th lowest point of a cell is its ground height, [1, 64]
    # --- Downsampling and outliers ---
    predecimation_size: 0.05       # scan-line thinning spacing before ground removal [m], 0 off or [0.01, voxel_size]
    voxel_size: 0.1                # voxel grid edge (centroid per voxel) [m], [0.02, 2]
    outlier_radius: 0.3            # radius of the isolated-return test [m], (0, 5]
    outlier_min_neighbors: 2       # a voxel needs this many others within outlier_radius; 0 = stage off, [0, 100]
    # --- Limits ---
    max_input_points: 4194304      # clouds with more points (width x height) are rejected (too_many_points), [1, 2^31]
    max_output_points: 100000      # cap on published points, uniformly subsampled above it, [1, 1e7]
    # --- Placing the cloud in odom ---
    pose_tolerance_s: 0.1          # a cloud with no /odom pose this close to its stamp is dropped [s], [0, 10]
    pose_buffer:
      history_s: 5.0               # odometry kept behind the newest pose [s], (0, 3600]
      max_poses: 2000              # cap on buffered odometry poses, [2, 1e6]
    # --- Node ---
    status_period: 5.0             # period of the status line (counts, p50 processing time) on the node clock [s], (0, 3600]
