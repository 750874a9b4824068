#include "orchard_nav/planner/inflated_occupancy.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
  inflation_radius_ = inflation_radius;
  width_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / resolution));
  height_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / resolution));
  const std::size_t cells = static_cast<std::size_t>(width_) * height_;
  clearance_.assign(cells, std::numeric_limits<double>::infinity());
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

  // 2. Clearance: every point lowers the clearance of the cell centres within inflation_radius
  //    of it to their exact distance (a square of cells around the point's cell covers them).
  //    Planar duplicates (the rings of a trunk seen at several heights) are stamped once.
  std::vector<Eigen::Vector2d> unique_points(points);
  auto less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(unique_points.begin(), unique_points.end(), less);
  unique_points.erase(std::unique(unique_points.begin(), unique_points.end()), unique_points.end());
  const int r_cells = static_cast<int>(std::ceil(inflation_radius / resolution)) + 1;
  for (const Eigen::Vector2d& p : unique_points) {
    const Eigen::Vector2i c = cellOf(p);
    const int x0 = std::max(0, c.x() - r_cells), x1 = std::min(width_ - 1, c.x() + r_cells);
    const int y0 = std::max(0, c.y() - r_cells), y1 = std::min(height_ - 1, c.y() + r_cells);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double d = (centreOf({x, y}) - p).norm();
        if (d >= inflation_radius) continue;
        double& best = clearance_[static_cast<std::size_t>(y) * width_ + x];
        best = std::min(best, d);
      }
    }
  }
}

}  // namespace orchard_nav::planner
