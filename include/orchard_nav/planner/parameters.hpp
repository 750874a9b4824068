// Parameters of the local planner of "Smooth-Planner: a robust gradient-based local trajectory
// planning method for non-holonomic orchard robots" (one struct, every field documented where it is
// declared: unit, meaning, default, valid range). Defaults marked [paper] come from the
// Smooth-Planner paper; the others are documented choices for a Bunker-class tracked robot.
#pragma once

#include <Eigen/Core>

#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::planner {

struct Parameters {
  // --- Robot footprint (paper eq. 2: d_safe = sqrt((L/2)^2 + (W/2)^2) + delta) ---------------
  /// L, robot length [m]. Default 1.0 (Bunker-class chassis; the paper does not give it). > 0.
  double robot_length = 1.0;
  /// W, robot width [m]. Default 0.75 (documented choice). > 0.
  double robot_width = 0.75;
  /// delta, safety buffer added to the circumscribed radius [m]. Default 0.10. >= 0.
  double safety_buffer = 0.10;

  // --- Trajectory representation ---------------------------------------------------------------
  /// P_b, degree of the uniform B-spline. Default 3 [paper: cubic]. Range [2, 5].
  int spline_degree = 3;
  /// Delta t, uniform knot interval [s]. Default 0.5 (0.3 m between control points at 0.6 m/s).
  /// Range (0, 5].
  double knot_interval = 0.5;
  /// Length of task path planned over [m]. Default 8.0. Range (0, 100].
  double horizon = 8.0;
  /// Speed used where the task path gives none [m/s]. Default 0.6 [paper: constant forward speed
  /// of the field trials]. Range (0, max_speed].
  double nominal_speed = 0.6;

  // --- Cost weights (paper eq. 5 and 8) ---------------------------------------------------------
  /// lambda_s, weight of the smoothness term J_s = sum ||A_i||^2. Default 1.0. > 0.
  double lambda_smoothness = 1.0;
  /// lambda_c, weight of the collision term J_c = sum d_i^3. Default 100 (pulls a colliding
  /// control point to within a few cm of its anchor against the smoothness term). > 0.
  double lambda_collision = 100.0;
  /// lambda_k, weight of the feasibility term J_k. Default 1.0. >= 0.
  double lambda_feasibility = 1.0;
  /// lambda_v, weight of the velocity penalties inside J_k. Default 10.0. >= 0.
  double lambda_velocity = 10.0;
  /// lambda_a, weight of the acceleration penalties inside J_k. Default 10.0. >= 0.
  double lambda_acceleration = 10.0;
  /// Extension (not in the paper, off by default): weight of the control-polygon curvature
  /// penalty sum g(kappa_i, curvature_max). 0 disables it. Default 0. >= 0.
  double lambda_curvature = 0.0;
  /// Extension (not in the paper): weight of J_path, the pull of control points without an anchor
  /// towards the initial trajectory on the task path; it makes the plan return to the path after
  /// an obstacle within a few metres instead of over the whole horizon. 0 gives the paper's cost.
  /// Default 0.5. >= 0.
  double lambda_path = 0.5;
  /// Extension (clearance_cost.hpp): weight of J_o, the one-sided penalty on the curve coming
  /// closer than d_safe + clearance_margin to the obstacle cloud. It keeps the margin where the
  /// anchors of J_c alone let the curve cut an obstacle's corner. 0 gives the paper's cost.
  /// Default 0: in the closed loop (orchard_nav_closed_loop, ci_smoke) 1000 pushed the detour
  /// 0.02-0.04 m wider with no clearance gain once Phi_0 rejoins the path properly. >= 0.
  double lambda_clearance = 0.0;
  /// kappa_max of the curvature extension [1/m]; use the track controller's 1/R_min. Default 10
  /// (controller paper: R_min = 0.10 m). > 0.
  double curvature_max = 10.0;

  // --- Kinematic limits (soft, through J_k) -----------------------------------------------------
  /// v_max [m/s]. Default 1.0 [paper: the kinematic model holds at low speed, < 1 m/s]. > 0.
  double max_speed = 1.0;
  /// a_max [m/s^2]. Default 1.0 (documented choice for a tracked chassis on soft ground). > 0.
  double max_acceleration = 1.0;

  // --- Front-end ---------------------------------------------------------------------------------
  /// Cell size of the OctoMap occupancy and of the A* grid [m]. Default 0.10. Range [0.02, 1].
  double astar_resolution = 0.10;
  /// Clearance buffer of the optimiser over d_safe [m]: control points closer than d_safe + this
  /// form the collision set and A* keeps this much more than d_safe where the free space allows
  /// (only the dense post-check uses d_safe itself). Without it a plan whose control points just
  /// clear d_safe passes a box corner a few cm inside d_safe (the curve cuts its control polygon)
  /// and is rejected. Default 0.10. Range [0, 1].
  double clearance_margin = 0.10;
  /// Margin added around the initial trajectory's control points to form the local window in
  /// which obstacles are considered and A* searches [m]. Default 3.0. Range [0.5, 50].
  double window_margin = 3.0;

  // --- Fused obstacle map (FusedObstacleMap: rolling planar OctoMap, cell = astar_resolution) ----
  /// Half side of the square window around the sensor that the map keeps [m]. Must cover the
  /// planning window: >= horizon + window_margin + 1 (1 m for the sensor mounting and the motion
  /// between clouds). Default 12. Range [1, 1000].
  double map_window_radius = 12.0;
  /// P(occupied | hit) of OctoMap's sensor model. Default 0.7 (OctoMap's). Range (0.5, 1).
  double map_prob_hit = 0.7;
  /// P(occupied | a ray passed through). Default 0.4 (OctoMap's). Range (0, 0.5).
  double map_prob_miss = 0.4;
  /// Lower clamp of a cell's occupancy probability. Default 0.12 (OctoMap's). Range (0, 0.5).
  double map_clamp_min = 0.12;
  /// Upper clamp: bounds how many see-through clouds clear a long-seen cell (6 with the
  /// defaults, so a moving obstacle leaves no trail). Default 0.9. Range (0.5, 1).
  double map_clamp_max = 0.9;
  /// Sub-grid on which the points of an occupied cell are kept (clearances exact to
  /// spacing * sqrt(2) / 2) [m]. Default 0.01. Range (0, astar_resolution].
  double map_point_spacing = 0.01;
  /// A ray clears a cell only when its height there is within the cell's hit heights +- this
  /// [m] (a ray above a low box proves nothing about it). Default 0.10. >= 0.
  double map_miss_height_tolerance = 0.10;
  /// Sensor origin in base_link [m], the start of the rays (the mounting of the LiDAR whose
  /// /obstacle_points the planner fuses). Default (0.3, 0, 0.9): the simulator's LiDAR, as in
  /// params/perception.yaml's mounting. Finite.
  double sensor_x = 0.3;
  double sensor_y = 0.0;
  double sensor_z = 0.9;

  // --- Optimiser (L-BFGS, LBFGS++) ---------------------------------------------------------------
  /// Iteration cap per L-BFGS solve. Default 200. Range [1, 100000].
  int max_iterations = 200;
  /// Wall-time cap of the whole optimisation of one cycle, retries included [s]. Default 0.02.
  /// Range (0, 10].
  double max_solve_time = 0.02;
  /// Stop when ||grad J|| <= gradient_tolerance * max(1, ||x||). Default 1e-2: on the
  /// benchmark's drive (bench_planner_replan, BM_ReplanStoppingRule) 1e-5 / 1e-6 took 45 hot
  /// iterations, 1e-3 / 1e-3 13 and 1e-2 / 1e-2 7 for the same plans (see docs/design.md
  /// §4); the dense post-check, not the gradient, guarantees clearance. Range (0, 1).
  double gradient_tolerance = 1e-2;
  /// Stop when the cost decreased by less than this fraction over 3 iterations (the plan stops
  /// improving). Default 1e-2 (with gradient_tolerance). Range [0, 1).
  double relative_cost_tolerance = 1e-2;

  // --- Post-check and retries --------------------------------------------------------------------
  /// Extra optimisations when the dense post-check still finds a collision. Default 2. [0, 10].
  int max_retries = 2;
  /// Factor applied to lambda_c on each retry. Default 4. Range [1, 100].
  double retry_collision_gain = 4.0;
  /// Smallest step of the dense post-check along the curve [m]. The check is exact for the
  /// continuous curve except within this step. Default 0.01. Range (0, 0.5].
  double check_min_step = 0.01;

  // --- Hot start ---------------------------------------------------------------------------------
  /// Use the previous cycle's solution (shifted to now) as initial guess. Default true.
  bool hot_start = true;
  /// The previous solution is reused only if it passes this close to the robot now [m].
  /// Default 0.3. > 0.
  double hot_start_max_deviation = 0.3;

  // --- Output ------------------------------------------------------------------------------------
  /// Arc-length spacing of the output samples [m]. Default 0.10. Range [0.01, 2].
  double output_spacing = 0.10;

  // --- Extensions beyond the paper (each false = the paper's form) ------------------------------
  // params/paper_pure.yaml sets all of these false and lambda_path, clearance_margin to 0 (with
  // lambda_curvature and lambda_clearance, already 0): the planner as the paper describes it.
  // docs/planner_extensions.md measures what each buys in the avoidance experiment.
  /// Phi_0 starts at the robot and blends into the task path over
  /// max(1 m, rejoin_length_per_offset * offset) of path length (a half-cosine weight on the
  /// offset). false (paper): Phi_0 is fitted to the task path's samples from the robot's projection
  /// on it; only its fixed start control points sit at the robot, so after a detour it rejoins at
  /// once and overshoots past the path. Default true.
  bool rejoin_blend = true;
  /// Length of the rejoin blend per metre of the robot's offset from the path (at least 1 m):
  /// it sets how fast a plan returns to the path after a detour (the return leg). Default 2.0.
  /// Plans starting at the robot (start_on_previous_plan false), on orchard_avoidance (closed
  /// loop, seed 1) 3.0 / 2.0 / 1.5 gave a full excursion of 12.7 / 10.1 / 9.3 s with a return
  /// overshoot of 0.033 / 0.044 / 0.049 m, and ci_smoke (the box level with a trunk) collided
  /// with 1.5 (footprint clearance 0.004 m): the shorter return swings the rear into the gap.
  /// Plans starting on the previous plan no longer borrow the tracker's corner cutting, so 3.0
  /// carried the detour 0.06 m wider past the box (max|e| 1.327 against 1.288 m); 2.0 gives
  /// 1.272-1.282 m over seeds 1-3, a 9.6 s excursion, and ci_smoke a 0.366 m clearance
  /// (docs/planner_extensions.md). Range [0.5, 20].
  double rejoin_length_per_offset = 2.5;
  /// The start acceleration is an optimisation variable (2 extra unknowns that move the first
  /// P_b control points together, keeping the start position and velocity). false (paper): the
  /// first P_b control points are fixed by the start position, velocity and acceleration.
  /// Default true.
  bool free_start_acceleration = true;
  /// While the robot is on the previous plan, the start speed and the start's normal
  /// acceleration are the previous plan's at now (curvature-continuous replanning, as
  /// EGO-Planner). false (paper: "starting at the robot's pose, heading and speed"): measured
  /// speed and no normal acceleration. Default true.
  bool start_from_previous_plan = true;
  /// The start's tangential acceleration closes the gap to the task path's speed in 1 s, at most
  /// max_acceleration / 2. false (paper): no tangential start acceleration. Default true.
  bool start_speed_recovery = true;
  /// While the robot is within plan_start_max_deviation of the previous plan, the plan starts
  /// from the previous plan's state at its point closest to the robot (position, velocity and
  /// acceleration; EGO-Planner and Fast-Planner replan from the previous trajectory's state, at
  /// the time due, for trackers that follow it in time; both of ours follow /local_plan by its
  /// shape, so the closest point), so that consecutive plans are one path over time and a
  /// tracker's lag stays a bounded tracking error instead of re-seeding every plan; beyond it
  /// (slip, start-up, a new task path, escaping) the plan starts at the robot. false (paper:
  /// "starting at the robot's pose, heading and speed"): every plan starts at the robot's position
  /// and heading. Default true.
  bool start_on_previous_plan = true;
  /// Largest distance between the robot and the previous plan's closest point for
  /// start_on_previous_plan [m]: beyond it the robot has left the plan (slip, a blocked wheel)
  /// and the plan starts at the robot. Default 0.2 (the trackers' error on orchard_avoidance
  /// stays below 0.07 m). Range (0, 2].
  double plan_start_max_deviation = 0.2;
  /// A retry moves the anchors of the still-colliding segment away from the obstacle along the
  /// distance gradient by the missing clearance. false (paper: it rejects gradient-based pushes
  /// from irregular surfaces): a retry only anchors the segment's other control points on the
  /// guiding path and raises lambda_c. Default true.
  bool retry_push_anchors = true;
  /// Two-tier A* (GridAStar): cells between d_safe and d_safe + clearance_margin are passable at
  /// a cost, so a gap narrower than 2 (d_safe + margin) is still found. false: A* on the grid
  /// inflated by d_safe + clearance_margin only (the paper's single inflation; identical when
  /// clearance_margin = 0). Default true.
  bool astar_two_tier = true;
  /// A* prefers the side a detour took in the previous cycle near the same place (cost x 1.5 on
  /// the other side), so replanning does not flip sides, and a colliding run keeps the previous
  /// cycle's guide without a search while it holds the full inflation (FrontEnd::run). false
  /// (paper): no memory, A* on every colliding run. Default true.
  bool astar_side_hysteresis = true;
  /// A collision left after the retries farther ahead than the braking distance publishes the
  /// clear part braking to rest 0.3 m before it (status collision_ahead), so a later cycle can
  /// still resolve it. false (paper): a stopping trajectory at once. Default true.
  bool brake_before_collision = true;

  // --- Input limits (oversized inputs are refused, not processed) -------------------------------
  /// Most obstacle points accepted per request. Default 500000. >= 1.
  int max_obstacle_points = 500000;
  /// Most task-path points accepted per request. Default 100000. >= 2.
  int max_path_points = 100000;

  /// d_safe = sqrt((L/2)^2 + (W/2)^2) + delta (paper eq. 2) [m].
  double safeDistance() const;
  /// r = sqrt((L/2)^2 + (W/2)^2), the footprint's circumscribed radius [m]: an obstacle farther
  /// than this from the centre cannot touch the robot in any heading.
  double circumscribedRadius() const;

  /// The sensor origin in the planning frame for a robot at `pose` (planar robot: z = sensor_z).
  Eigen::Vector3d sensorOrigin(const Pose2D& pose) const;

  /// Checks every row of parameterSchema() (planner/parameter_schema.hpp) and the cross-field
  /// rules (nominal_speed <= max_speed, map_window_radius >= horizon + window_margin + 1,
  /// map_point_spacing <= astar_resolution).
  /// @throws parameters::ParameterValueError (a std::invalid_argument) naming the first
  /// parameter out of range and what was expected.
  void validate() const;
};

}  // namespace orchard_nav::planner
