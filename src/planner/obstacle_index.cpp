#include "orchard_nav/planner/obstacle_index.hpp"

#include <cmath>
#include <limits>
#include <nanoflann.hpp>
#include <stdexcept>

namespace orchard_nav::planner {

/// nanoflann dataset adaptor over the owned point vector.
struct PointsAdaptor {
  std::vector<Eigen::Vector2d> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t idx, std::size_t dim) const { return points[idx](dim); }
  template <class BBox>
  bool kdtree_get_bbox(BBox& /*bb*/) const {
    return false;
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                        PointsAdaptor, 2, std::uint32_t>;

struct ObstacleIndex::Impl {
  PointsAdaptor data;
  std::unique_ptr<KdTree> tree;
};

ObstacleIndex::ObstacleIndex() : impl_(std::make_unique<Impl>()) {}
ObstacleIndex::~ObstacleIndex() = default;
ObstacleIndex::ObstacleIndex(ObstacleIndex&&) noexcept = default;
ObstacleIndex& ObstacleIndex::operator=(ObstacleIndex&&) noexcept = default;

void ObstacleIndex::build(std::vector<Eigen::Vector2d> points) {
  for (const auto& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("ObstacleIndex: points must be finite");
  }
  impl_->tree.reset();
  impl_->data.points = std::move(points);
  if (impl_->data.points.empty()) return;
  impl_->tree =
      std::make_unique<KdTree>(2, impl_->data, nanoflann::KDTreeSingleIndexAdaptorParams(16));
}

bool ObstacleIndex::empty() const { return impl_->data.points.empty(); }

const std::vector<Eigen::Vector2d>& ObstacleIndex::points() const { return impl_->data.points; }

double ObstacleIndex::nearestDistance(const Eigen::Vector2d& q) const {
  return nearestDistance(q, nullptr);
}

double ObstacleIndex::nearestDistance(const Eigen::Vector2d& q, Eigen::Vector2d* nearest) const {
  if (!impl_->tree) return std::numeric_limits<double>::infinity();
  std::uint32_t index = 0;
  double dist2 = 0.0;
  nanoflann::KNNResultSet<double, std::uint32_t> result(1);
  result.init(&index, &dist2);
  const double query[2] = {q.x() + offset_.x(), q.y() + offset_.y()};
  impl_->tree->findNeighbors(result, query, nanoflann::SearchParams());
  if (nearest != nullptr) *nearest = impl_->data.points[index] - offset_;
  return std::sqrt(dist2);
}

}  // namespace orchard_nav::planner
