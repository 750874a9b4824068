#include "region_filters.hpp"

#include <cmath>
#include <stdexcept>

namespace orchard_nav::perception::detail {
namespace {

bool inside(const AxisBox& box, float x, float y, float z) {
  return x >= box.min_x && x <= box.max_x && y >= box.min_y && y <= box.max_y && z >= box.min_z &&
         z <= box.max_z;
}

bool isDisabled(const AxisBox& box) {
  return box.min_x == 0.0 && box.max_x == 0.0 && box.min_y == 0.0 && box.max_y == 0.0 &&
         box.min_z == 0.0 && box.max_z == 0.0;
}

constexpr std::int64_t kMaxBitmapCells = std::int64_t{1} << 28;

}  // namespace

Eigen::Isometry3d mountingTransform(const MountingPose& mounting) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(mounting.yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(mounting.pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(mounting.roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(mounting.x, mounting.y, mounting.z);
  return t;
}

void transformAndCrop(const std::vector<Point3f>& in, const Eigen::Isometry3d& transform,
                      double min_range, const AxisBox& crop, const AxisBox& self_filter,
                      std::vector<Point3f>& out) {
  out.clear();
  out.reserve(in.size());
  const Eigen::Matrix3f r = transform.linear().cast<float>();
  const Eigen::Vector3f t = transform.translation().cast<float>();
  const bool use_self_filter = !isDisabled(self_filter);
  const auto min_range_squared = static_cast<float>(min_range * min_range);
  for (const Point3f& p : in) {
    if (p.x * p.x + p.y * p.y + p.z * p.z < min_range_squared) {
      continue;
    }
    const Eigen::Vector3f q = r * Eigen::Vector3f(p.x, p.y, p.z) + t;
    if (!inside(crop, q.x(), q.y(), q.z())) {
      continue;
    }
    if (use_self_filter && inside(self_filter, q.x(), q.y(), q.z())) {
      continue;
    }
    out.push_back(Point3f{q.x(), q.y(), q.z()});
  }
}

void transformPoints(const std::vector<Point3f>& in, const Eigen::Isometry3d& transform,
                     std::vector<Point3f>& out) {
  out.resize(in.size());
  const Eigen::Matrix3d r = transform.linear();
  const Eigen::Vector3d t = transform.translation();
  for (std::size_t i = 0; i < in.size(); ++i) {
    // In double: odom coordinates can be kilometres from the origin.
    const Eigen::Vector3d q = r * Eigen::Vector3d(in[i].x, in[i].y, in[i].z) + t;
    out[i] =
        Point3f{static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())};
  }
}

FirstPointDecimator::FirstPointDecimator(double cell_size, const AxisBox& region) {
  if (!(std::isfinite(cell_size) && cell_size > 0.0)) {
    throw std::invalid_argument("perception.predecimation_size must be > 0 m");
  }
  const double inverse = 1.0 / cell_size;
  inverse_cell_ = static_cast<float>(inverse);
  const double cx = std::ceil((region.max_x - region.min_x) * inverse);
  const double cy = std::ceil((region.max_y - region.min_y) * inverse);
  const double cz = std::ceil((region.max_z - region.min_z) * inverse);
  if (!(cx >= 1.0 && cy >= 1.0 && cz >= 1.0) ||
      cx * cy * cz > static_cast<double>(kMaxBitmapCells)) {
    throw std::invalid_argument(
        "perception.predecimation_size is too small for the crop box: the bitmap would exceed "
        "2^28 cells");
  }
  // +1 per axis: a point exactly on a max bound falls in one extra cell.
  nx_ = static_cast<std::int64_t>(cx) + 1;
  ny_ = static_cast<std::int64_t>(cy) + 1;
  nz_ = static_cast<std::int64_t>(cz) + 1;
  min_[0] = static_cast<float>(region.min_x);
  min_[1] = static_cast<float>(region.min_y);
  min_[2] = static_cast<float>(region.min_z);
  extent_[0] = static_cast<float>(nx_);
  extent_[1] = static_cast<float>(ny_);
  extent_[2] = static_cast<float>(nz_);
  bits_.assign(static_cast<std::size_t>((nx_ * ny_ * nz_ + 63) / 64), 0);
}

std::int64_t FirstPointDecimator::cellIndex(const Point3f& p) const {
  // Float is exact enough here (a cell is >= 1 cm; |coordinates| < 1e4 m after the crop) and
  // twice as fast; a point that lands one cell off only changes which duplicate is kept.
  const float fx = (p.x - min_[0]) * inverse_cell_;
  const float fy = (p.y - min_[1]) * inverse_cell_;
  const float fz = (p.z - min_[2]) * inverse_cell_;
  if (!(fx >= 0.0F && fy >= 0.0F && fz >= 0.0F && fx < extent_[0] && fy < extent_[1] &&
        fz < extent_[2])) {
    return -1;
  }
  return (static_cast<std::int64_t>(fz) * ny_ + static_cast<std::int64_t>(fy)) * nx_ +
         static_cast<std::int64_t>(fx);
}

void FirstPointDecimator::decimate(std::vector<Point3f>& points) {
  std::size_t kept = 0;
  touched_.clear();
  for (const Point3f& p : points) {
    const std::int64_t cell = cellIndex(p);
    if (cell < 0) {
      continue;
    }
    const auto word_index = static_cast<std::size_t>(cell >> 6);
    const std::uint64_t bit = std::uint64_t{1} << (cell & 63);
    std::uint64_t& word = bits_[word_index];
    if ((word & bit) != 0) {
      continue;
    }
    if (word == 0) {
      touched_.push_back(word_index);
    }
    word |= bit;
    points[kept++] = p;
  }
  points.resize(kept);
  for (const std::size_t word_index : touched_) {
    bits_[word_index] = 0;
  }
}

void capPoints(std::vector<Point3f>& points, std::size_t max_points) {
  if (max_points == 0 || points.size() <= max_points) {
    return;
  }
  const std::size_t stride = (points.size() + max_points - 1) / max_points;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    points[kept++] = points[i];
  }
  points.resize(kept);
}

}  // namespace orchard_nav::perception::detail
