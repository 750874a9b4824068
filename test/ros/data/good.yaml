# A parameter file as ros2 launch passes it.
/**:
  ros__parameters:
    use_sim_time: false
planner:
  ros__parameters:
    rate_hz: 20.0
    horizon: 8           # integer literal for a double: accepted
    mode: clipped_p2p
    weights: [1.0, 2, 3.5]
    limits:
      vmax: 0.8
