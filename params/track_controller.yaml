# Parameters of the track_controller node (orchard_nav_track_controller), with their defaults.
# Controller values are Table 1 of "Curvature-Constrained Motion Planning Method for
# Differential-Drive Mobile Robot Platforms" (Krecht & Ballagi 2026) where it gives one; see
# include/orchard_nav/controller/parameters.hpp for the full meaning and valid range of each.
track_controller:
  ros__parameters:
    rate_hz: 10.0                  # control loop and /cmd_vel rate [Hz], (0, 1000]
    v_nom: 0.6                     # nominal speed, for pause waypoints without a moving predecessor [m/s], (0, max_speed]
    v_align: 0.25                  # forward speed while aligning (never turns in place) [m/s], (0, max_speed]
    v_min: 0.15                    # speed reached when slowing before a stop [m/s], (0, v_nom]
    max_speed: 1.0                 # cap on every commanded speed; faster waypoints are reported [m/s], [v_nom, 10]
    reach_radius: 0.15             # a waypoint closer than this is reached [m], (0, 10]
    heading_tolerance: 0.4         # Goto <-> Align switch on |heading error| [rad], (0, pi)
    distance_regularizer: 0.25     # eps in kappa = dtheta / max(d, eps) [m], (0, 10]
    min_turning_radius: 0.10       # R_min; kappa_max = 1 / R_min [m], (0, 1000]
    tangent_blending_radius: 0.8   # aim point slides along the path tangent inside this radius, 0 off [m], [0, 100]
    goal_slowdown_distance: 1.0    # slow linearly to v_min over this path length before a stop, 0 off [m], [0, 100]
    align_on_arc: true             # Align turns at least on the forward arc through the waypoint (eq. 12) and, clipped, straight while it is inside the tightest turn; false = the paper's law alone
    finish_abeam: true             # the last waypoint finishes when abeam (heading held inside reach_radius); false = on entering reach_radius
    pause_duration: 2.0            # time at rest at a zero-speed waypoint [s], [0, 3600]
    lookahead_distance: 1.0        # Pure Pursuit lookahead L, pure_pursuit mode only [m], (0, 100]
    mode: clipped_p2p              # steering law for /waypoints missions: clipped_p2p | unclipped_p2p | pure_pursuit
    aim_distance: 0.0              # P2P modes: aim at the path point this far ahead, 0 = at the next waypoint (paper) [m], 0 or [0.05, 100]
    local_plan_mode: pure_pursuit  # steering law for /local_plan (the P2P laws command half the plan's curvature: docs/planner_extensions.md): same choices
    local_plan_lookahead: 0.8      # Pure Pursuit lookahead L for /local_plan [m], (0, 100]
    local_plan_aim_distance: 0.4   # P2P modes on /local_plan: aim at the plan point this far ahead of the robot, 0 = drive to waypoints taken from the plan [m], 0 or [0.05, 100]
    local_plan_spacing: 0.5        # P2P modes on /local_plan with local_plan_aim_distance 0: waypoints this far apart along the plan (paper's rule n = max(ceil(l/s) - 1, 0)), 0 = every pose [m], 0 or [0.05, 100]
    control_on_plan: true          # also run a control cycle (publish /cmd_vel) when a new /local_plan arrives, so the command reacts at once
    resample_spacing: 0.0          # densify every mission to this waypoint spacing, 0 off [m], 0 or [0.01, 100]
    autostart: true                # drive a new trajectory at once; false: wait for ~/start
    odom_timeout: 0.2              # /odom older than this (at reception) -> zero Twist [s], (0, 60]; 10 periods of 50 Hz odometry, so lost odometry stops the robot within 0.3 s
    plan_timeout: 0.2              # a followed /local_plan older than this -> zero Twist [s], (0, 60]; 2 periods of the 10 Hz planner, so a dead planner stops the robot within 0.3 s
    publish_stamped: false         # publish geometry_msgs/TwistStamped instead of Twist on /cmd_vel
    robot_base_frame: base_link    # header.frame_id of a TwistStamped command
    max_waypoints: 10000           # longer PoseArray / Path / speed arrays are rejected, [1, 100000]
    status_period: 5.0             # period of the status log line, 0 off [s], [0, 3600]
