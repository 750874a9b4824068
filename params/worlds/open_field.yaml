# Open, flat ground with no trees: the controller paper's waypoint trials (no obstacles).
world:
  rows:
    count: 0
  ground:
    slope_x: 0.0
    amplitude: 0.0
