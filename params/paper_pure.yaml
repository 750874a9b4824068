# The paper-pure profile: every extension beyond the two papers off, so the planner is
# Smooth-Planner as its paper describes it and the controller acts on its own timer only. Load it
# after the node's own file, e.g.
#   orchard_nav_planner --ros-args --params-file params/planner.yaml --params-file params/paper_pure.yaml
# The same values are the paper_pure variant of params/scenarios/orchard_avoidance_ablation.yaml;
# docs/planner_extensions.md describes each extension and what it buys.
planner:
  ros__parameters:
    lambda_path: 0.0               # no pull of free control points to the task path (J = Js + Jc + Jk)
    clearance_margin: 0.0          # collision set and A* inflation at d_safe itself
    lambda_clearance: 0.0          # no one-sided clearance term (already the default)
    lambda_curvature: 0.0          # no curvature term (already the default)
    rejoin_blend: false
    free_start_acceleration: false
    start_from_previous_plan: false
    start_speed_recovery: false
    start_on_previous_plan: false
    retry_push_anchors: false
    astar_two_tier: false
    astar_side_hysteresis: false
    brake_before_collision: false
track_controller:
  ros__parameters:
    control_on_plan: false         # /cmd_vel only on the controller's 10 Hz timer
