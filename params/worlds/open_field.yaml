# Open, flat ground with no trees (no obstacles): the waypoint trials of "Curvature-Constrained
# Motion Planning Method for Differential-Drive Mobile Robot Platforms".
world:
  rows:
    count: 0
  ground:
    slope_x: 0.0
    amplitude: 0.0
