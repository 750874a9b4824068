#include "orchard_nav/perception/ground_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace orchard_nav::perception {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr std::int64_t kMaxCells = 4'194'304;

void require(bool condition, const std::string& what) {
  if (!condition) {
    throw std::invalid_argument("perception.ground." + what);
  }
}

// Row-major index of the cell holding grid coordinates (fx, fy), or -1 outside the nx x ny grid.
int gridCell(double fx, double fy, int nx, int ny) {
  if (!(fx >= 0.0 && fy >= 0.0 && fx < nx && fy < ny)) {
    return -1;
  }
  return static_cast<int>(fy) * nx + static_cast<int>(fx);
}

}  // namespace

GroundFilter::GroundFilter(const GroundParameters& parameters, const AxisBox& region)
    : parameters_(parameters), region_(region) {
  require(std::isfinite(parameters.cell_size) && parameters.cell_size >= 0.05 &&
              parameters.cell_size <= 5.0,
          "cell_size must be in [0.05, 5] m");
  require(std::isfinite(parameters.max_slope) && parameters.max_slope > 0.0 &&
              parameters.max_slope <= 1.2,
          "max_slope must be in (0, 1.2] rad");
  require(std::isfinite(parameters.obstacle_height) && parameters.obstacle_height > 0.0 &&
              parameters.obstacle_height <= 2.0,
          "obstacle_height must be in (0, 2] m");
  require(parameters.rank >= 1 && parameters.rank <= 64, "rank must be in [1, 64]");
  const double span_x = region.max_x - region.min_x;
  const double span_y = region.max_y - region.min_y;
  if (!(std::isfinite(span_x) && std::isfinite(span_y) && span_x > 0.0 && span_y > 0.0)) {
    throw std::invalid_argument("perception.crop must have min < max on x and y");
  }
  const double cells_x = std::ceil(span_x / parameters.cell_size);
  const double cells_y = std::ceil(span_y / parameters.cell_size);
  require(cells_x * cells_y <= static_cast<double>(kMaxCells),
          "cell_size too small for the crop box: the grid would exceed 4,194,304 cells");
  inverse_cell_ = 1.0 / parameters.cell_size;
  nx_ = static_cast<int>(cells_x);
  ny_ = static_cast<int>(cells_y);
  const auto cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  lowest_.assign(cells * static_cast<std::size_t>(parameters.rank), kInf);
  count_.assign(cells, 0);
  ground_.assign(cells, kInf);
}

int GroundFilter::cellIndex(float x, float y) const {
  const double fx = (static_cast<double>(x) - region_.min_x) * inverse_cell_;
  const double fy = (static_cast<double>(y) - region_.min_y) * inverse_cell_;
  return gridCell(fx, fy, nx_, ny_);
}

float GroundFilter::groundHeightAt(float x, float y) const {
  const int cell = cellIndex(x, y);
  return cell < 0 ? kInf : ground_[static_cast<std::size_t>(cell)];
}

void GroundFilter::removeGround(std::vector<Point3f>& points) {
  const auto rank = static_cast<std::size_t>(parameters_.rank);
  std::fill(count_.begin(), count_.end(), 0);

  // 1. Per cell, the `rank` lowest z values, kept sorted by insertion (rank is small). In
  //    locals: a store through count_'s uint8_t may alias anything, so members and the
  //    vectors' data pointers would be reloaded after every point.
  point_cells_.resize(points.size());
  const Point3f* const point = points.data();
  int* const point_cell = point_cells_.data();
  float* const lowest_base = lowest_.data();
  std::uint8_t* const count = count_.data();
  const double min_x = region_.min_x;
  const double min_y = region_.min_y;
  const double inverse_cell = inverse_cell_;
  const int nx = nx_;
  const int ny = ny_;
  for (std::size_t k = 0, n_points = points.size(); k < n_points; ++k) {
    const Point3f& p = point[k];
    const double fx = (static_cast<double>(p.x) - min_x) * inverse_cell;
    const double fy = (static_cast<double>(p.y) - min_y) * inverse_cell;
    const int cell = gridCell(fx, fy, nx, ny);
    point_cell[k] = cell;
    if (cell < 0) {
      continue;
    }
    float* lowest = lowest_base + static_cast<std::size_t>(cell) * rank;
    const std::size_t held = count[cell];
    if (held == rank && p.z >= lowest[rank - 1]) {
      continue;
    }
    std::size_t i = held < rank ? held : rank - 1;
    count[cell] = static_cast<std::uint8_t>(held < rank ? held + 1 : held);
    while (i > 0 && lowest[i - 1] > p.z) {
      lowest[i] = lowest[i - 1];
      --i;
    }
    lowest[i] = p.z;
  }

  // 2. m(c): the rank-th lowest value, or the highest held when the cell has fewer points.
  for (std::size_t c = 0; c < ground_.size(); ++c) {
    ground_[c] = count_[c] == 0 ? kInf : lowest_[c * rank + count_[c] - 1];
  }

  // 3. Lower envelope G(c) = min_c' m(c') + tan(max_slope) |c - c'| (chamfer metric), by
  //    a forward raster pass over the upper-left neighbours and a backward one over the
  //    lower-right ones (Rosenfeld & Pfaltz' two-pass distance transform).
  const auto straight = static_cast<float>(parameters_.cell_size * std::tan(parameters_.max_slope));
  const float diagonal = straight * std::sqrt(2.0F);
  const auto relax = [&](int x, int y, int nxo, int nyo, float weight) {
    const int xn = x + nxo;
    const int yn = y + nyo;
    if (xn < 0 || yn < 0 || xn >= nx_ || yn >= ny_) {
      return;
    }
    float& g = ground_[static_cast<std::size_t>(y) * nx_ + x];
    g = std::min(g, ground_[static_cast<std::size_t>(yn) * nx_ + xn] + weight);
  };
  for (int y = 0; y < ny_; ++y) {
    for (int x = 0; x < nx_; ++x) {
      relax(x, y, -1, 0, straight);
      relax(x, y, -1, -1, diagonal);
      relax(x, y, 0, -1, straight);
      relax(x, y, 1, -1, diagonal);
    }
  }
  for (int y = ny_ - 1; y >= 0; --y) {
    for (int x = nx_ - 1; x >= 0; --x) {
      relax(x, y, 1, 0, straight);
      relax(x, y, 1, 1, diagonal);
      relax(x, y, 0, 1, straight);
      relax(x, y, -1, 1, diagonal);
    }
  }

  // 4. Keep what stands clear of the local ground.
  const auto clearance = static_cast<float>(parameters_.obstacle_height);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const int cell = point_cells_[k];
    if (cell < 0 || points[k].z > ground_[static_cast<std::size_t>(cell)] + clearance) {
      points[kept++] = points[k];
    }
  }
  points.resize(kept);
}

}  // namespace orchard_nav::perception
