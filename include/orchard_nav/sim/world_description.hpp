// What an orchard world is made of, as a scenario file describes it. The World class turns
// one description and a seed into concrete trunks, canopies, ground and obstacles.
//
// Defaults reproduce the Smooth-Planner field site ("Smooth-Planner: a robust gradient-based local
// trajectory planning method for non-holonomic orchard robots"): rows along +x, 4.5 m row
// spacing, 1.5 m plant spacing; two rows bound one alley centred on y = 0.
#pragma once

#include <string>
#include <vector>

namespace orchard_nav::sim {

/// Tree rows: row r (0-based) runs along +x at y = first_row_y + r·spacing, with plants at
/// x = start_x + j·plant_spacing for j = 0 … ⌊length/plant_spacing⌋.
struct RowsDescription {
  int count = 2;                     ///< number of rows [-], 0 … 1000 (0: no trees)
  double spacing = 4.5;              ///< distance between row centre lines [m], > 0
  double plant_spacing = 1.5;        ///< distance between trees along a row [m], > 0
  double length = 30.0;              ///< row length [m], ≥ 0
  double start_x = -5.0;             ///< x of the first tree of every row [m]
  double first_row_y = -2.25;        ///< y of row 0 [m]
  double missing_probability = 0.0;  ///< chance a plant position is empty [-], [0, 1]
};

/// Tree shape: a trunk (upright cylinder from below the ground to the canopy centre) and a
/// canopy (ellipsoid whose bottom is at trunk_height above the ground). Every "jitter" is the
/// half width of a uniform distribution around the mean, drawn per tree from the seed.
struct TreeDescription {
  double trunk_radius = 0.06;          ///< mean trunk radius [m], > 0
  double trunk_radius_jitter = 0.015;  ///< [m], [0, trunk_radius)
  double trunk_height = 0.7;           ///< mean canopy bottom above ground [m], > 0
  double trunk_height_jitter = 0.1;    ///< [m], [0, trunk_height)
  double position_jitter = 0.05;       ///< trunk offset from its nominal x and y [m], ≥ 0
  bool canopy = true;                  ///< whether trees have a canopy
  double canopy_radius = 0.7;          ///< mean horizontal canopy semi-axis [m], > 0
  double canopy_radius_jitter =
      0.15;                         ///< per semi-axis (x and y separately) [m], [0, canopy_radius)
  double canopy_half_height = 0.9;  ///< mean vertical canopy semi-axis [m], > 0
  double canopy_half_height_jitter = 0.1;  ///< [m], [0, canopy_half_height)
};

/// Ground: h = base_height + slope_x·x + slope_y·y + Σ of `waves` sinusoids whose amplitudes
/// sum to `amplitude` (so the surface stays within ±amplitude of the plane), wavelengths
/// uniform in [wavelength_min, wavelength_max], directions and phases uniform, from the seed.
struct GroundDescription {
  double base_height = 0.0;      ///< [m]
  double slope_x = 0.005;        ///< [m/m], |·| ≤ 0.5
  double slope_y = 0.0;          ///< [m/m], |·| ≤ 0.5
  double amplitude = 0.03;       ///< bound of the undulation [m], [0, 1]
  int waves = 4;                 ///< number of sinusoids [-], 0 … 64
  double wavelength_min = 3.0;   ///< [m], > 0
  double wavelength_max = 10.0;  ///< [m], ≥ wavelength_min
};

/// An upright box obstacle standing on the ground (its bottom is 5 cm below the ground at its
/// centre so that it never floats over a hollow).
struct BoxObstacleDescription {
  std::string name;     ///< label used in collision reports; empty: "box_<index>"
  double x = 0.0;       ///< centre [m]
  double y = 0.0;       ///< centre [m]
  double yaw = 0.0;     ///< [rad]
  double length = 0.5;  ///< along its own x [m], > 0
  double width = 0.5;   ///< along its own y [m], > 0
  double height = 1.0;  ///< above the ground [m], > 0
};

/// An upright cylindrical obstacle standing on the ground (bottom 5 cm below it).
struct CylinderObstacleDescription {
  std::string name;      ///< label used in collision reports; empty: "cylinder_<index>"
  double x = 0.0;        ///< axis [m]
  double y = 0.0;        ///< axis [m]
  double radius = 0.25;  ///< [m], > 0
  double height = 1.0;   ///< above the ground [m], > 0
};

struct WorldDescription {
  RowsDescription rows;
  TreeDescription trees;
  GroundDescription ground;
  std::vector<BoxObstacleDescription> boxes;
  std::vector<CylinderObstacleDescription> cylinders;

  /// Throws std::invalid_argument naming the first invalid field (e.g. "rows.spacing") and
  /// the expected range.
  void validate() const;
};

}  // namespace orchard_nav::sim
