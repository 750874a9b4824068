// The simulated orchard: ground, tree trunks and canopies, box and cylinder obstacles, built
// deterministically from a WorldDescription and a seed, with fast ray casting for the LiDAR.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/sim/height_field.hpp"
#include "orchard_nav/sim/shapes.hpp"
#include "orchard_nav/sim/spatial_grid.hpp"
#include "orchard_nav/sim/world_description.hpp"

namespace orchard_nav::sim {

/// What a ray hit or a footprint touched.
enum class ObjectKind : std::uint8_t { kNone = 0, kGround, kTrunk, kCanopy, kBox, kCylinder };

/// "ground", "trunk", "canopy", "box", "cylinder" or "none".
const char* toString(ObjectKind kind);

/// One object of the world: its kind and its index in the list of that kind (trees() for
/// trunks and canopies, boxes(), cylinders()).
struct ObjectRef {
  ObjectKind kind = ObjectKind::kNone;
  std::size_t index = 0;
  bool operator==(const ObjectRef& o) const { return kind == o.kind && index == o.index; }
};

/// A tree: its row and plant index, trunk and (optional) canopy.
struct Tree {
  int row = 0;
  int plant = 0;
  VerticalCylinder trunk;
  std::optional<Ellipsoid> canopy;
};

struct NamedBox {
  std::string name;
  OrientedBox shape;
};

struct NamedCylinder {
  std::string name;
  VerticalCylinder shape;
};

/// A ray's first hit in the world.
struct WorldHit {
  double t = 0.0;          ///< ray parameter (range for a unit direction) [m]
  Eigen::Vector3d normal;  ///< outward unit surface normal
  ObjectRef object;
};

class World {
 public:
  /// Builds the world. Tree jitter and missing plants, and the ground waves, are drawn from a
  /// std::mt19937_64 seeded with `seed` (the same description and seed give the same world).
  /// Throws std::invalid_argument if the description does not validate.
  World(const WorldDescription& description, std::uint64_t seed);

  /// Builds a world from explicit parts (tests, hand-made scenes); the grid indexes them.
  World(HeightField ground, std::vector<Tree> trees, std::vector<NamedBox> boxes,
        std::vector<NamedCylinder> cylinders);

  /// First hit in (t_min, t_max) over the ground and every object.
  /// Objects are found by walking the 2D grid cells the ray crosses in order, skipping cells
  /// whose objects' z range the ray is above or below, and stopping once the best hit lies
  /// before the current cell's exit; the ground is then marched (see
  /// HeightField::intersect) only up to the nearest object hit.
  /// @pre ray.direction has unit length. A non-finite ray, or t_min ≥ t_max, hits nothing.
  std::optional<WorldHit> castRay(const Ray& ray, double t_min, double t_max) const;

  const HeightField& ground() const { return ground_; }
  const std::vector<Tree>& trees() const { return trees_; }
  const std::vector<NamedBox>& boxes() const { return boxes_; }
  const std::vector<NamedCylinder>& cylinders() const { return cylinders_; }

  /// A readable name, e.g. "trunk 12 (row 1, plant 3)", "box 'pallet'".
  std::string describe(const ObjectRef& object) const;

 private:
  std::optional<SurfaceHit> intersectObject(const Ray& ray, const ObjectRef& object, double t_min,
                                            double t_max) const;
  void buildGrid();

  HeightField ground_;
  std::vector<Tree> trees_;
  std::vector<NamedBox> boxes_;
  std::vector<NamedCylinder> cylinders_;
  std::vector<ObjectRef> refs_;  // grid item i is object refs_[i]
  SpatialGrid grid_;
};

}  // namespace orchard_nav::sim
