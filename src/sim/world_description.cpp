#include "orchard_nav/sim/world_description.hpp"

#include "validation.hpp"

namespace orchard_nav::sim {
namespace {

constexpr const char* kOwner = "WorldDescription";
using detail::require;
using detail::requireFinite;
using detail::requireNonNegative;
using detail::requirePositive;
using detail::requireRange;

void requireJitter(const std::string& field, double jitter, double mean) {
  require(std::isfinite(jitter) && jitter >= 0.0 && jitter < mean, kOwner, field, jitter,
          "a value in [0, mean) so that every drawn size stays > 0");
}

}  // namespace

void WorldDescription::validate() const {
  require(rows.count >= 0 && rows.count <= 1000, kOwner, "rows.count", rows.count,
          "an integer in [0, 1000]");
  requirePositive(kOwner, "rows.spacing", rows.spacing);
  requirePositive(kOwner, "rows.plant_spacing", rows.plant_spacing);
  requireRange(kOwner, "rows.length", rows.length, 0.0, 10000.0, "a value in [0, 10000] m");
  require(rows.length / rows.plant_spacing <= 100000.0, kOwner, "rows.plant_spacing",
          rows.plant_spacing, "at most 100000 plants per row (length / plant_spacing)");
  requireFinite(kOwner, "rows.start_x", rows.start_x);
  requireFinite(kOwner, "rows.first_row_y", rows.first_row_y);
  requireRange(kOwner, "rows.missing_probability", rows.missing_probability, 0.0, 1.0,
               "a probability in [0, 1]");

  requirePositive(kOwner, "trees.trunk_radius", trees.trunk_radius);
  requireJitter("trees.trunk_radius_jitter", trees.trunk_radius_jitter, trees.trunk_radius);
  requirePositive(kOwner, "trees.trunk_height", trees.trunk_height);
  requireJitter("trees.trunk_height_jitter", trees.trunk_height_jitter, trees.trunk_height);
  requireNonNegative(kOwner, "trees.position_jitter", trees.position_jitter);
  requirePositive(kOwner, "trees.canopy_radius", trees.canopy_radius);
  requireJitter("trees.canopy_radius_jitter", trees.canopy_radius_jitter, trees.canopy_radius);
  requirePositive(kOwner, "trees.canopy_half_height", trees.canopy_half_height);
  requireJitter("trees.canopy_half_height_jitter", trees.canopy_half_height_jitter,
                trees.canopy_half_height);

  requireFinite(kOwner, "ground.base_height", ground.base_height);
  requireRange(kOwner, "ground.slope_x", ground.slope_x, -0.5, 0.5, "a slope in [-0.5, 0.5]");
  requireRange(kOwner, "ground.slope_y", ground.slope_y, -0.5, 0.5, "a slope in [-0.5, 0.5]");
  requireRange(kOwner, "ground.amplitude", ground.amplitude, 0.0, 1.0, "a value in [0, 1] m");
  require(ground.waves >= 0 && ground.waves <= 64, kOwner, "ground.waves", ground.waves,
          "an integer in [0, 64]");
  requirePositive(kOwner, "ground.wavelength_min", ground.wavelength_min);
  require(std::isfinite(ground.wavelength_max) && ground.wavelength_max >= ground.wavelength_min,
          kOwner, "ground.wavelength_max", ground.wavelength_max,
          "a finite value >= ground.wavelength_min");

  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const std::string p = "boxes[" + std::to_string(i) + "].";
    const BoxObstacleDescription& b = boxes[i];
    requireFinite(kOwner, p + "x", b.x);
    requireFinite(kOwner, p + "y", b.y);
    requireFinite(kOwner, p + "yaw", b.yaw);
    requirePositive(kOwner, p + "length", b.length);
    requirePositive(kOwner, p + "width", b.width);
    requirePositive(kOwner, p + "height", b.height);
  }
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    const std::string p = "cylinders[" + std::to_string(i) + "].";
    const CylinderObstacleDescription& c = cylinders[i];
    requireFinite(kOwner, p + "x", c.x);
    requireFinite(kOwner, p + "y", c.y);
    requirePositive(kOwner, p + "radius", c.radius);
    requirePositive(kOwner, p + "height", c.height);
  }
}

}  // namespace orchard_nav::sim
