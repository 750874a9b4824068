#include "orchard_nav/sim/spatial_grid.hpp"

#include <stdexcept>

namespace orchard_nav::sim {

SpatialGrid::SpatialGrid(const std::vector<AxisAlignedBounds>& items, double cell_size)
    : cell_(cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    throw std::invalid_argument("SpatialGrid: cell_size must be finite and > 0");
  }
  if (items.empty()) {
    return;
  }
  double x_min = items[0].x_min;
  double y_min = items[0].y_min;
  double x_max = items[0].x_max;
  double y_max = items[0].y_max;
  z_min_ = items[0].z_min;
  z_max_ = items[0].z_max;
  for (const AxisAlignedBounds& b : items) {
    x_min = std::min(x_min, b.x_min);
    y_min = std::min(y_min, b.y_min);
    x_max = std::max(x_max, b.x_max);
    y_max = std::max(y_max, b.y_max);
    z_min_ = std::min(z_min_, b.z_min);
    z_max_ = std::max(z_max_, b.z_max);
  }
  if (!std::isfinite(x_max - x_min) || !std::isfinite(y_max - y_min) || !std::isfinite(z_min_) ||
      !std::isfinite(z_max_)) {
    throw std::invalid_argument("SpatialGrid: item bounds must be finite");
  }
  constexpr double kMaxCellsPerAxis = 4096.0;
  x0_ = x_min;
  y0_ = y_min;
  const double extent = std::max(x_max - x_min, y_max - y_min);
  if (extent / cell_ >= kMaxCellsPerAxis - 1.0) {
    // A huge world: coarsen the cells rather than allocate an enormous grid.
    cell_ = extent / (kMaxCellsPerAxis - 2.0);
  }
  nx_ = static_cast<int>(std::floor((x_max - x_min) / cell_)) + 1;
  ny_ = static_cast<int>(std::floor((y_max - y_min) / cell_)) + 1;
  const auto cellRange = [&](const AxisAlignedBounds& b, int* ix0, int* iy0, int* ix1, int* iy1) {
    *ix0 = cellIndex(b.x_min - x0_, nx_);
    *iy0 = cellIndex(b.y_min - y0_, ny_);
    *ix1 = cellIndex(b.x_max - x0_, nx_);
    *iy1 = cellIndex(b.y_max - y0_, ny_);
  };

  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::uint32_t> counts(cells, 0);
  cell_z_min_.assign(cells, std::numeric_limits<double>::infinity());
  cell_z_max_.assign(cells, -std::numeric_limits<double>::infinity());
  for (const AxisAlignedBounds& b : items) {
    int ix0, iy0, ix1, iy1;
    cellRange(b, &ix0, &iy0, &ix1, &iy1);
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) {
        const int c = iy * nx_ + ix;
        ++counts[c];
        cell_z_min_[c] = std::min(cell_z_min_[c], b.z_min);
        cell_z_max_[c] = std::max(cell_z_max_[c], b.z_max);
      }
    }
  }
  offsets_.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) {
    offsets_[c + 1] = offsets_[c] + counts[c];
  }
  items_.assign(offsets_[cells], 0);
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < items.size(); ++i) {
    int ix0, iy0, ix1, iy1;
    cellRange(items[i], &ix0, &iy0, &ix1, &iy1);
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) {
        items_[fill[iy * nx_ + ix]++] = static_cast<std::uint32_t>(i);
      }
    }
  }
}

}  // namespace orchard_nav::sim
