#include "orchard_nav/sim/world.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "orchard_nav/sim/random.hpp"

namespace orchard_nav::sim {
namespace {

// Cell edge of the ray-casting grid [m]: about one canopy radius, so a cell holds a few trees.
constexpr double kGridCellSize = 1.0;
// Obstacles and trunks reach this far under the ground so they never float over a hollow [m].
constexpr double kBuriedDepth = 0.05;
constexpr double kTwoPi = 6.283185307179586;

HeightField makeGround(const GroundDescription& g, std::uint64_t seed) {
  std::mt19937_64 rng(deriveSeed(seed, RandomStream::kGround));
  std::uniform_real_distribution<double> wavelength(g.wavelength_min, g.wavelength_max);
  std::uniform_real_distribution<double> angle(0.0, kTwoPi);
  std::vector<GroundWave> waves;
  for (int k = 0; k < g.waves; ++k) {
    const double lambda = wavelength(rng);
    const double direction = angle(rng);
    const double phase = angle(rng);
    const double wavenumber = kTwoPi / lambda;
    // Equal shares: the amplitudes sum to g.amplitude, the bound the description promises.
    waves.push_back({g.amplitude / g.waves, wavenumber * std::cos(direction),
                     wavenumber * std::sin(direction), phase});
  }
  return HeightField(g.base_height, g.slope_x, g.slope_y, std::move(waves));
}

std::vector<Tree> makeTrees(const RowsDescription& rows, const TreeDescription& t,
                            const HeightField& ground, std::uint64_t seed) {
  std::mt19937_64 rng(deriveSeed(seed, RandomStream::kTrees));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> probability(0.0, 1.0);
  const int plants = static_cast<int>(std::floor(rows.length / rows.plant_spacing + 1e-9)) + 1;
  std::vector<Tree> trees;
  for (int r = 0; r < rows.count; ++r) {
    const double row_y = rows.first_row_y + r * rows.spacing;
    for (int j = 0; j < plants; ++j) {
      // Every value is drawn for every plant position, missing or not, so that the missing
      // probability does not shift the other trees' shapes.
      const bool missing = probability(rng) < rows.missing_probability;
      const double x = rows.start_x + j * rows.plant_spacing + t.position_jitter * unit(rng);
      const double y = row_y + t.position_jitter * unit(rng);
      const double radius = t.trunk_radius + t.trunk_radius_jitter * unit(rng);
      const double trunk_height = t.trunk_height + t.trunk_height_jitter * unit(rng);
      const double rx = t.canopy_radius + t.canopy_radius_jitter * unit(rng);
      const double ry = t.canopy_radius + t.canopy_radius_jitter * unit(rng);
      const double rz = t.canopy_half_height + t.canopy_half_height_jitter * unit(rng);
      if (missing) {
        continue;
      }
      const double h = ground.height(x, y);
      Tree tree;
      tree.row = r;
      tree.plant = j;
      tree.trunk = VerticalCylinder{x, y, radius, h - kBuriedDepth, h + trunk_height};
      if (t.canopy) {
        const double cz = h + trunk_height + rz;
        tree.canopy = Ellipsoid{Eigen::Vector3d(x, y, cz), Eigen::Vector3d(rx, ry, rz)};
        tree.trunk.z_max = cz;  // the trunk carries on into the canopy
      }
      trees.push_back(tree);
    }
  }
  return trees;
}

// Index of every grid item: which object it is.
std::vector<ObjectRef> objectRefs(const std::vector<Tree>& trees, std::size_t boxes,
                                  std::size_t cylinders) {
  std::vector<ObjectRef> refs;
  for (std::size_t i = 0; i < trees.size(); ++i) {
    refs.push_back({ObjectKind::kTrunk, i});
    if (trees[i].canopy) {
      refs.push_back({ObjectKind::kCanopy, i});
    }
  }
  for (std::size_t i = 0; i < boxes; ++i) {
    refs.push_back({ObjectKind::kBox, i});
  }
  for (std::size_t i = 0; i < cylinders; ++i) {
    refs.push_back({ObjectKind::kCylinder, i});
  }
  return refs;
}

}  // namespace

const char* toString(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kGround:
      return "ground";
    case ObjectKind::kTrunk:
      return "trunk";
    case ObjectKind::kCanopy:
      return "canopy";
    case ObjectKind::kBox:
      return "box";
    case ObjectKind::kCylinder:
      return "cylinder";
    case ObjectKind::kNone:
      break;
  }
  return "none";
}

World::World(const WorldDescription& description, std::uint64_t seed) {
  description.validate();
  ground_ = makeGround(description.ground, seed);
  trees_ = makeTrees(description.rows, description.trees, ground_, seed);
  for (std::size_t i = 0; i < description.boxes.size(); ++i) {
    const BoxObstacleDescription& b = description.boxes[i];
    const double h = ground_.height(b.x, b.y);
    boxes_.push_back({b.name.empty() ? "box_" + std::to_string(i) : b.name,
                      OrientedBox{b.x, b.y, b.yaw, 0.5 * b.length, 0.5 * b.width, h - kBuriedDepth,
                                  h + b.height}});
  }
  for (std::size_t i = 0; i < description.cylinders.size(); ++i) {
    const CylinderObstacleDescription& c = description.cylinders[i];
    const double h = ground_.height(c.x, c.y);
    cylinders_.push_back({c.name.empty() ? "cylinder_" + std::to_string(i) : c.name,
                          VerticalCylinder{c.x, c.y, c.radius, h - kBuriedDepth, h + c.height}});
  }
  buildGrid();
}

World::World(HeightField ground, std::vector<Tree> trees, std::vector<NamedBox> boxes,
             std::vector<NamedCylinder> cylinders)
    : ground_(std::move(ground)),
      trees_(std::move(trees)),
      boxes_(std::move(boxes)),
      cylinders_(std::move(cylinders)) {
  buildGrid();
}

void World::buildGrid() {
  refs_ = objectRefs(trees_, boxes_.size(), cylinders_.size());
  std::vector<AxisAlignedBounds> bounds;
  bounds.reserve(refs_.size());
  for (const ObjectRef& ref : refs_) {
    switch (ref.kind) {
      case ObjectKind::kTrunk:
        bounds.push_back(boundsOf(trees_[ref.index].trunk));
        break;
      case ObjectKind::kCanopy:
        bounds.push_back(boundsOf(*trees_[ref.index].canopy));
        break;
      case ObjectKind::kBox:
        bounds.push_back(boundsOf(boxes_[ref.index].shape));
        break;
      default:
        bounds.push_back(boundsOf(cylinders_[ref.index].shape));
        break;
    }
  }
  grid_ = SpatialGrid(bounds, kGridCellSize);
}

std::optional<SurfaceHit> World::intersectObject(const Ray& ray, const ObjectRef& object,
                                                 double t_min, double t_max) const {
  switch (object.kind) {
    case ObjectKind::kTrunk:
      return intersect(ray, trees_[object.index].trunk, t_min, t_max);
    case ObjectKind::kCanopy:
      return intersect(ray, *trees_[object.index].canopy, t_min, t_max);
    case ObjectKind::kBox:
      return intersect(ray, boxes_[object.index].shape, t_min, t_max);
    case ObjectKind::kCylinder:
      return intersect(ray, cylinders_[object.index].shape, t_min, t_max);
    default:
      return std::nullopt;
  }
}

std::optional<WorldHit> World::castRay(const Ray& ray, double t_min, double t_max) const {
  std::optional<WorldHit> best;
  if (!ray.origin.allFinite() || !ray.direction.allFinite() || !(t_min < t_max)) {
    return best;  // a broken ray sees nothing
  }
  grid_.traverse(ray, t_min, t_max,
                 [&](const std::uint32_t* first, const std::uint32_t* last, double, double t_out) {
                   for (const std::uint32_t* it = first; it != last; ++it) {
                     const ObjectRef& ref = refs_[*it];
                     if (const auto hit = intersectObject(ray, ref, t_min, t_max)) {
                       best = WorldHit{hit->t, hit->normal, ref};
                       t_max = hit->t;
                     }
                   }
                   // A hit before this cell's exit cannot be beaten by a later cell.
                   return !(best && best->t <= t_out);
                 });
  // The ground last: an object hit shortens the stretch to march.
  if (const auto g = ground_.intersect(ray, t_min, t_max)) {
    best = WorldHit{g->t, g->normal, {ObjectKind::kGround, 0}};
  }
  return best;
}

std::string World::describe(const ObjectRef& object) const {
  const std::string index = std::to_string(object.index);
  switch (object.kind) {
    case ObjectKind::kTrunk:
    case ObjectKind::kCanopy: {
      if (object.index >= trees_.size()) {
        break;
      }
      const Tree& t = trees_[object.index];
      return std::string(toString(object.kind)) + " " + index + " (row " + std::to_string(t.row) +
             ", plant " + std::to_string(t.plant) + ")";
    }
    case ObjectKind::kBox:
      if (object.index < boxes_.size()) {
        return "box '" + boxes_[object.index].name + "'";
      }
      break;
    case ObjectKind::kCylinder:
      if (object.index < cylinders_.size()) {
        return "cylinder '" + cylinders_[object.index].name + "'";
      }
      break;
    case ObjectKind::kGround:
      return "ground";
    case ObjectKind::kNone:
      return "none";
  }
  return std::string(toString(object.kind)) + " " + index + " (out of range)";
}

}  // namespace orchard_nav::sim
