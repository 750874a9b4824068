# Every world description key with its default value (the test test_sim_yaml checks that this
# file loads to exactly WorldDescription{}); a template for the `world:` section of a scenario.
rows:
  count: 2                  # rows along +x
  spacing: 4.5              # m between row centre lines (Smooth-Planner)
  plant_spacing: 1.5        # m between trees (Smooth-Planner)
  length: 30.0              # m
  start_x: -5.0             # m, first tree of every row
  first_row_y: -2.25        # m, row 0; with 2 rows the alley is centred on y = 0
  missing_probability: 0.0
trees:
  trunk_radius: 0.06        # m
  trunk_radius_jitter: 0.015
  trunk_height: 0.7         # m, canopy bottom above ground
  trunk_height_jitter: 0.1
  position_jitter: 0.05     # m
  canopy: true
  canopy_radius: 0.7        # m, horizontal semi-axis
  canopy_radius_jitter: 0.15
  canopy_half_height: 0.9   # m, vertical semi-axis
  canopy_half_height_jitter: 0.1
ground:
  base_height: 0.0          # m
  slope_x: 0.005            # m/m
  slope_y: 0.0
  amplitude: 0.03           # m, bound of the undulation
  waves: 4
  wavelength_min: 3.0       # m
  wavelength_max: 10.0      # m
boxes: []                   # [{name, x, y, yaw, length, width, height}]
cylinders: []               # [{name, x, y, radius, height}]
