#include "orchard_nav/planner/inflated_occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace orchard_nav::planner {

Eigen::Vector2i InflatedOccupancy::cellOf(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d local = (p + offset_ - origin_) / resolution_;
  return {static_cast<int>(std::floor(local.x())), static_cast<int>(std::floor(local.y()))};
}

Eigen::Vector2d InflatedOccupancy::centreOf(const Eigen::Vector2i& cell) const {
  return origin_ - offset_ + (cell.cast<double>() + Eigen::Vector2d::Constant(0.5)) * resolution_;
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
  offset_ = Eigen::Vector2d::Zero();
  resolution_ = resolution;
  origin_ = lo;
  inflation_radius_ = inflation_radius;
  width_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / resolution));
  height_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / resolution));
  const std::size_t cells = static_cast<std::size_t>(width_) * height_;
  seen_.assign(cells, 0);

  // 1. Occupied cells, counted once each.
  occupied_cells_ = 0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2i c = cellOf(p);
    if (!inside(c)) continue;
    std::uint8_t& s = seen_[static_cast<std::size_t>(c.y()) * width_ + c.x()];
    if (s != 0) continue;
    s = 1;
    ++occupied_cells_;
  }

  // 2. Clearance, lazily: the distinct planar points (the rings of a trunk seen at several
  //    heights collapse) are bucketed on an inflation_radius grid over the window grown by the
  //    radius; clearance() searches the 3 x 3 buckets around a cell centre.
  clearance_.assign(cells, std::numeric_limits<double>::quiet_NaN());
  std::vector<Eigen::Vector2d> unique_points(points);
  auto less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(unique_points.begin(), unique_points.end(), less);
  unique_points.erase(std::unique(unique_points.begin(), unique_points.end()), unique_points.end());
  bucket_size_ = std::max(inflation_radius, resolution);
  bucket_origin_ = lo - Eigen::Vector2d::Constant(bucket_size_);
  bucket_width_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / bucket_size_)) + 3;
  bucket_height_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / bucket_size_)) + 3;
  const auto bucket_of = [this](const Eigen::Vector2d& p) {
    const Eigen::Vector2d b = (p - bucket_origin_) / bucket_size_;
    return Eigen::Vector2i(static_cast<int>(std::floor(b.x())),
                           static_cast<int>(std::floor(b.y())));
  };
  const std::size_t buckets = static_cast<std::size_t>(bucket_width_) * bucket_height_;
  std::vector<int> count(buckets + 1, 0);
  std::vector<int> bucket_index(unique_points.size(), -1);
  for (std::size_t i = 0; i < unique_points.size(); ++i) {
    const Eigen::Vector2i b = bucket_of(unique_points[i]);
    if (b.x() < 0 || b.y() < 0 || b.x() >= bucket_width_ || b.y() >= bucket_height_) continue;
    bucket_index[i] = b.y() * bucket_width_ + b.x();
    ++count[static_cast<std::size_t>(bucket_index[i]) + 1];
  }
  for (std::size_t b = 1; b <= buckets; ++b) count[b] += count[b - 1];
  bucket_start_ = count;
  bucket_points_.assign(static_cast<std::size_t>(count[buckets]), Eigen::Vector2d::Zero());
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (std::size_t i = 0; i < unique_points.size(); ++i) {
    if (bucket_index[i] < 0) continue;
    bucket_points_[static_cast<std::size_t>(fill[static_cast<std::size_t>(bucket_index[i])]++)] =
        unique_points[i];
  }
}

double InflatedOccupancy::clearance(const Eigen::Vector2i& cell) const {
  if (!inside(cell)) return 0.0;
  double& cached = clearance_[static_cast<std::size_t>(cell.y()) * width_ + cell.x()];
  if (!std::isnan(cached)) return cached;
  const Eigen::Vector2d c = centreOf(cell) + offset_;
  const Eigen::Vector2d b = (c - bucket_origin_) / bucket_size_;
  const int bx = static_cast<int>(std::floor(b.x())), by = static_cast<int>(std::floor(b.y()));
  // Squared distances in the loop, one square root at the end: this is the inner loop of A*.
  double best2 = std::numeric_limits<double>::infinity();
  for (int y = std::max(0, by - 1); y <= std::min(bucket_height_ - 1, by + 1); ++y) {
    for (int x = std::max(0, bx - 1); x <= std::min(bucket_width_ - 1, bx + 1); ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * bucket_width_ + x;
      for (int i = bucket_start_[k]; i < bucket_start_[k + 1]; ++i) {
        best2 = std::min(best2, (bucket_points_[static_cast<std::size_t>(i)] - c).squaredNorm());
      }
    }
  }
  const double best = std::sqrt(best2);
  // Exact below the radius (every point within it lies in the 3 x 3 buckets); beyond, +inf.
  cached = best < inflation_radius_ ? best : std::numeric_limits<double>::infinity();
  return cached;
}

}  // namespace orchard_nav::planner
