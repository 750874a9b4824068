#include "orchard_nav/planner/inflated_occupancy.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchard_nav::planner {
namespace {

/// Height of the single z slice the planar cloud is projected onto (window-local frame).
constexpr double kSliceZ = 0.0;

}  // namespace

struct InflatedOccupancy::Impl {
  std::unique_ptr<octomap::OcTree> tree;
};

InflatedOccupancy::InflatedOccupancy() : impl_(std::make_unique<Impl>()) {}
InflatedOccupancy::~InflatedOccupancy() = default;

std::size_t InflatedOccupancy::occupiedVoxels() const {
  if (!impl_->tree) return 0;
  std::size_t n = 0;
  for (auto it = impl_->tree->begin_leafs(), end = impl_->tree->end_leafs(); it != end; ++it) {
    if (impl_->tree->isNodeOccupied(*it)) ++n;
  }
  return n;
}

Eigen::Vector2i InflatedOccupancy::cellOf(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d local = (p - origin_) / resolution_;
  return {static_cast<int>(std::floor(local.x())), static_cast<int>(std::floor(local.y()))};
}

Eigen::Vector2d InflatedOccupancy::centreOf(const Eigen::Vector2i& cell) const {
  return origin_ + (cell.cast<double>() + Eigen::Vector2d::Constant(0.5)) * resolution_;
}

void InflatedOccupancy::build(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& lo,
                              const Eigen::Vector2d& hi, double resolution,
                              double inflation_radius) {
  if (!lo.allFinite() || !hi.allFinite() || !(hi.x() > lo.x()) || !(hi.y() > lo.y()) ||
      (hi - lo).maxCoeff() > 2000.0) {
    throw std::invalid_argument("InflatedOccupancy: window must be finite, non-empty, <= 2000 m");
  }
  if (!std::isfinite(resolution) || resolution < 0.01 || resolution > 10.0) {
    throw std::invalid_argument("InflatedOccupancy: resolution must be in [0.01, 10] m");
  }
  if (!std::isfinite(inflation_radius) || inflation_radius < 0.0) {
    throw std::invalid_argument("InflatedOccupancy: inflation_radius must be finite and >= 0");
  }
  if (!impl_->tree || impl_->tree->getResolution() != resolution) {
    impl_->tree = std::make_unique<octomap::OcTree>(resolution);
  } else {
    impl_->tree->clear();
  }
  resolution_ = resolution;
  origin_ = lo;
  width_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / resolution));
  height_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / resolution));
  const std::size_t cells = static_cast<std::size_t>(width_) * height_;
  blocked_.assign(cells, 0);
  seen_.assign(cells, 0);

  // 1. Occupancy into the OctoMap, each planar cell inserted once (the dense `seen_` mask only
  //    avoids repeated tree descents for the many points of one voxel).
  octomap::OcTree& tree = *impl_->tree;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2i c = cellOf(p);
    if (!inside(c)) continue;
    std::uint8_t& s = seen_[static_cast<std::size_t>(c.y()) * width_ + c.x()];
    if (s != 0) continue;
    s = 1;
    const Eigen::Vector2d centre = centreOf(c) - origin_;
    octomap::OcTreeKey key;
    if (!tree.coordToKeyChecked(centre.x(), centre.y(), kSliceZ, key)) continue;
    tree.updateNode(key, true, /*lazy_eval=*/true);
  }

  // 2. Inflation: stamp a disc of radius inflation_radius around each occupied leaf centre.
  const int r_cells = static_cast<int>(std::ceil(inflation_radius / resolution));
  const double r2 = inflation_radius * inflation_radius;
  std::vector<Eigen::Vector2i> disc;
  for (int dy = -r_cells; dy <= r_cells; ++dy) {
    for (int dx = -r_cells; dx <= r_cells; ++dx) {
      if ((dx * dx + dy * dy) * resolution * resolution <= r2) disc.emplace_back(dx, dy);
    }
  }
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    const Eigen::Vector2i cell = cellOf(origin_ + Eigen::Vector2d(c.x(), c.y()));
    for (const Eigen::Vector2i& d : disc) {
      const Eigen::Vector2i n = cell + d;
      if (inside(n)) blocked_[static_cast<std::size_t>(n.y()) * width_ + n.x()] = 1;
    }
  }
}

}  // namespace orchard_nav::planner
