# Parameters of the planner node (orchard_nav_planner), with their defaults. The planner values
# are planner::Parameters 1:1 (include/orchard_nav/planner/parameters.hpp has the full meaning,
# unit and valid range of each); [paper] marks the values of "Smooth-Planner:
# a robust gradient-based local trajectory planning method for non-holonomic orchard robots".
planner:
  ros__parameters:
    # --- Robot footprint: d_safe = sqrt((L/2)^2 + (W/2)^2) + delta = 0.725 m with these ---
    robot_length: 1.0              # L, robot length [m], > 0
    robot_width: 0.75              # W, robot width [m], > 0
    safety_buffer: 0.10            # delta, added to the circumscribed radius [m], >= 0
    # --- Trajectory representation ---
    spline_degree: 3               # P_b, degree of the uniform B-spline [paper: cubic], [2, 5]
    knot_interval: 0.5             # Delta t, uniform knot interval [s], (0, 5]
    horizon: 8.0                   # length of task path planned over [m], (0, 100]
    nominal_speed: 0.6             # speed where the task path gives none [m/s] [paper], (0, max_speed]
    # --- Cost weights J = lambda_s Js + lambda_c Jc + lambda_k Jk (paper eq. 5 and 8) ---
    lambda_smoothness: 1.0         # lambda_s, weight of J_s = sum ||A_i||^2, > 0
    lambda_collision: 100.0        # lambda_c, weight of J_c = sum d_i^3, > 0
    lambda_feasibility: 1.0        # lambda_k, weight of the feasibility term J_k, >= 0
    lambda_velocity: 10.0          # lambda_v, weight of the velocity penalties inside J_k, >= 0
    lambda_acceleration: 10.0      # lambda_a, weight of the acceleration penalties inside J_k, >= 0
    lambda_curvature: 0.0          # extension: control-polygon curvature penalty weight, 0 off, >= 0
    lambda_path: 0.5               # extension: pull of free control points to the task path, 0 = paper's cost, >= 0
    lambda_clearance: 0.0          # extension: one-sided penalty (d_safe + clearance_margin - d)^3 on the curve near obstacles (e.g. 1000), 0 = paper's cost, >= 0
    curvature_max: 10.0            # kappa_max of the curvature extension (controller's 1/R_min) [1/m], > 0
    # --- Kinematic limits (soft, through J_k) ---
    max_speed: 1.0                 # v_max [m/s] [paper: < 1 m/s], > 0
    max_acceleration: 1.0          # a_max; also the braking of stopping plans [m/s^2], > 0
    # --- Front-end ---
    astar_resolution: 0.10         # cell size of the OctoMap occupancy and the A* grid [m], [0.02, 1]
    clearance_margin: 0.10         # optimiser's buffer over d_safe: collision set and A* keep d_safe + this where there is room, so the curve (which cuts its control polygon) still passes the d_safe post-check [m], [0, 1]
    window_margin: 3.0             # margin around the initial trajectory for obstacles and A* [m], [0.5, 50]
    # --- Fused obstacle map (rolling planar OctoMap, log-odds; cell = astar_resolution) ---
    map_window_radius: 12.0        # half side of the square window kept around the sensor [m], >= horizon + window_margin + 1
    map_prob_hit: 0.7              # P(occupied | hit), (0.5, 1)
    map_prob_miss: 0.4             # P(occupied | a ray passed through), (0, 0.5): a return seen once is cleared by 3 clouds seeing through it
    map_clamp_min: 0.12            # lower probability clamp, (0, 0.5)
    map_clamp_max: 0.9             # upper clamp, (0.5, 1): any cell is cleared by at most 6 see-through clouds (no trail)
    map_point_spacing: 0.01        # sub-grid of the points kept per cell [m], (0, astar_resolution]
    map_miss_height_tolerance: 0.10  # a ray clears a cell only within its hit heights +- this [m], >= 0
    sensor_x: 0.3                  # sensor origin in base_link (rays of the fused map) [m] (the simulator's LiDAR, as perception.yaml mounting)
    sensor_y: 0.0
    sensor_z: 0.9
    # --- Optimiser (L-BFGS) ---
    max_iterations: 200            # iteration cap per L-BFGS solve, [1, 100000]
    max_solve_time: 0.02           # wall-time cap of one cycle's optimisation, retries included [s], (0, 10]
    gradient_tolerance: 1.0e-2     # stop when ||grad J|| <= this * max(1, ||x||), (0, 1)
    relative_cost_tolerance: 1.0e-2  # stop when the cost fell by less than this over 3 iterations, [0, 1)
    # --- Post-check and retries ---
    max_retries: 2                 # extra optimisations when the dense post-check finds a collision, [0, 10]
    retry_collision_gain: 4.0      # factor on lambda_c at each retry, [1, 100]
    check_min_step: 0.01           # smallest step of the dense post-check along the curve [m], (0, 0.5]
    # --- Hot start ---
    hot_start: true                # start from the previous cycle's solution shifted to now
    hot_start_max_deviation: 0.3   # reuse it only if it passes this close to the robot [m], > 0
    # --- Extensions beyond the paper: false = the paper's form (params/paper_pure.yaml turns all off) ---
    rejoin_blend: true             # Phi_0 blends from the robot's offset into the task path (paper: fitted to the path from the projection)
    rejoin_length_per_offset: 2.5  # the blend runs over max(1 m, this x offset) of path: the return leg after a detour, [0.5, 20]
    free_start_acceleration: true  # the start acceleration is optimised (paper: first P_b control points fixed by the start state)
    start_from_previous_plan: true # start speed and normal acceleration from the previous plan (paper: measured speed, no acceleration)
    start_speed_recovery: true     # start tangential acceleration towards the path speed, <= a_max/2 (paper: none)
    start_on_previous_plan: true   # start each plan on the previous plan (closest point to the robot) while within plan_start_max_deviation (paper: at the robot)
    plan_start_max_deviation: 0.2  # robot-to-previous-plan distance beyond which the plan starts at the robot [m], (0, 2]
    retry_push_anchors: true       # retries push the anchors away along the distance gradient (paper: no gradient pushes)
    astar_two_tier: true           # A* may enter clearance_margin at a cost in narrow gaps (paper: one inflation)
    astar_side_hysteresis: true    # A* prefers the previous cycle's detour side (paper: no memory)
    brake_before_collision: true   # a collision far ahead brakes before it, status collision_ahead (paper: stopping trajectory at once)
    # --- Output ---
    output_spacing: 0.10           # arc-length spacing of the /local_plan poses [m], [0.01, 2]
    # --- Planner input limits ---
    max_obstacle_points: 500000    # most obstacle points the planner accepts per cycle, >= 1
    max_path_points: 100000        # most task-path points the planner accepts per cycle, >= 2
    # --- Node ---
    rate_hz: 10.0                  # planning and publishing rate; a new cloud also triggers a cycle (at most 2x this) [Hz], (0, 100]
    odom_timeout: 0.5              # odometry older than this: no plan is published [s], [0.001, 60]
    cloud_timeout: 0.25            # obstacle cloud older than this (or none yet): a plan holding the robot where it is is published [s], [0.001, 60]; 2.5 periods of the 10 Hz LiDAR, so a dead perception stops the robot within 0.3 s
    max_cloud_points: 200000       # larger /obstacle_points clouds (width x height) are rejected before decoding, >= 1
    max_path_poses: 10000          # longer /plan or /waypoints are rejected, >= 1
