// A uniform 2D grid over the xy bounds of a set of items, walked cell by cell along a ray
// (Amanatides & Woo, "A fast voxel traversal algorithm", 1987), so a ray only meets the
// objects near its path. Each cell also keeps the z range of its items so a ray passing over
// or under them skips the cell.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "orchard_nav/sim/shapes.hpp"

namespace orchard_nav::sim {

class SpatialGrid {
 public:
  /// An empty grid: traverse() visits nothing.
  SpatialGrid() = default;

  /// Indexes item i (its bounds items[i]) in every cell its xy bounds overlap.
  /// @pre cell_size > 0 (throws std::invalid_argument otherwise).
  SpatialGrid(const std::vector<AxisAlignedBounds>& items, double cell_size);

  /// Calls visit(const std::uint32_t* first, const std::uint32_t* last, t_in, t_out) for each
  /// non-skipped cell the ray crosses within (t_min, t_max), nearest first; [t_in, t_out] is
  /// the ray's stretch inside the cell. Stops when visit returns false.
  template <class Visit>
  void traverse(const Ray& ray, double t_min, double t_max, Visit&& visit) const;

  bool empty() const { return items_.empty(); }
  int cellsX() const { return nx_; }
  int cellsY() const { return ny_; }

 private:
  // Cell of a coordinate offset from the grid origin, clamped to [0, n − 1] before the
  // conversion to int (a far-away or non-finite value must not overflow it).
  int cellIndex(double offset, int n) const {
    const double i = std::floor(offset / cell_);
    if (!(i >= 0.0)) {
      return 0;
    }
    return i >= n - 1 ? n - 1 : static_cast<int>(i);
  }

  bool cellSkipped(int cell, double z_in, double z_out) const {
    const double lo = std::min(z_in, z_out);
    const double hi = std::max(z_in, z_out);
    return lo > cell_z_max_[cell] || hi < cell_z_min_[cell];
  }

  double x0_ = 0.0;
  double y0_ = 0.0;
  double cell_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  double z_min_ = 0.0;
  double z_max_ = 0.0;
  std::vector<std::uint32_t> offsets_;  // CSR: cell c holds items_[offsets_[c] … offsets_[c+1])
  std::vector<std::uint32_t> items_;
  std::vector<double> cell_z_min_;
  std::vector<double> cell_z_max_;
};

template <class Visit>
void SpatialGrid::traverse(const Ray& ray, double t_min, double t_max, Visit&& visit) const {
  if (items_.empty()) {
    return;
  }
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kTiny = 1e-12;

  // Clip to the grid's box (x, y and the items' z range).
  double t0 = t_min;
  double t1 = t_max;
  const double lo[3] = {x0_, y0_, z_min_};
  const double hi[3] = {x0_ + nx_ * cell_, y0_ + ny_ * cell_, z_max_};
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < kTiny) {
      if (o[i] < lo[i] || o[i] > hi[i]) {
        return;
      }
      continue;
    }
    double ta = (lo[i] - o[i]) / d[i];
    double tb = (hi[i] - o[i]) / d[i];
    if (ta > tb) {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) {
    return;
  }

  const double px = o.x() + t0 * d.x();
  const double py = o.y() + t0 * d.y();
  int ix = cellIndex(px - x0_, nx_);
  int iy = cellIndex(py - y0_, ny_);
  const int step_x = d.x() > 0.0 ? 1 : -1;
  const int step_y = d.y() > 0.0 ? 1 : -1;
  const double delta_x = std::abs(d.x()) < kTiny ? kInf : cell_ / std::abs(d.x());
  const double delta_y = std::abs(d.y()) < kTiny ? kInf : cell_ / std::abs(d.y());
  double next_x = kInf;
  double next_y = kInf;
  if (std::abs(d.x()) >= kTiny) {
    const double boundary = x0_ + (ix + (step_x > 0 ? 1 : 0)) * cell_;
    next_x = (boundary - o.x()) / d.x();
  }
  if (std::abs(d.y()) >= kTiny) {
    const double boundary = y0_ + (iy + (step_y > 0 ? 1 : 0)) * cell_;
    next_y = (boundary - o.y()) / d.y();
  }

  double t_in = t0;
  while (true) {
    const double t_out = std::min({next_x, next_y, t1});
    const int cell = iy * nx_ + ix;
    const std::uint32_t first = offsets_[cell];
    const std::uint32_t last = offsets_[cell + 1];
    if (first != last && !cellSkipped(cell, o.z() + t_in * d.z(), o.z() + t_out * d.z())) {
      if (!visit(items_.data() + first, items_.data() + last, t_in, t_out)) {
        return;
      }
    }
    if (t_out >= t1) {
      return;
    }
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
    } else {
      iy += step_y;
      next_y += delta_y;
    }
    if (ix < 0 || ix >= nx_ || iy < 0 || iy >= ny_) {
      return;
    }
    t_in = t_out;
  }
}

}  // namespace orchard_nav::sim
