#include "isolated_returns.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace orchard_nav::perception::detail {
namespace {

constexpr int kAxisBits = 21;
constexpr std::int64_t kAxisOffset = std::int64_t{1} << (kAxisBits - 1);
constexpr std::int64_t kAxisMax = (std::int64_t{1} << kAxisBits) - 1;

// Cell coordinate of v, offset to be non-negative and clamped to 21 bits (clamping is
// monotonic, so points within one cell of each other stay so, and the distance test stays
// exact: only points beyond +-2^20 cells, outside any crop box, share border cells).
std::uint64_t cellOf(float v, double inverse_edge) {
  const double c = std::floor(static_cast<double>(v) * inverse_edge) + kAxisOffset;
  return static_cast<std::uint64_t>(std::clamp(c, 0.0, static_cast<double>(kAxisMax)));
}

// x, then y, then z: the 3 cells (x, y, z-1..z+1) of a column are consecutive keys.
std::uint64_t key(std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  return (x << (2 * kAxisBits)) | (y << kAxisBits) | z;
}

}  // namespace

IsolatedReturnFilter::IsolatedReturnFilter(double radius, int min_neighbors)
    : radius_(static_cast<float>(radius)), min_neighbors_(min_neighbors) {}

int IsolatedReturnFilter::countNeighbours(std::size_t entry,
                                          const std::vector<Point3f>& points) const {
  const Entry& self = entries_[entry];
  const Point3f& p = points[self.index];
  const float radius_squared = radius_ * radius_;
  int found = 0;
  // Counts the run [begin, end) of entries; true once min_neighbors are found.
  const auto count = [&](auto begin, auto end) {
    for (auto it = begin; it != end; ++it) {
      const Point3f& q = points[it->index];
      const float dx = q.x - p.x;
      const float dy = q.y - p.y;
      const float dz = q.z - p.z;
      if (it->index != self.index && dx * dx + dy * dy + dz * dz <= radius_squared &&
          ++found >= min_neighbors_) {
        return true;
      }
    }
    return false;
  };
  const std::uint64_t x = self.key >> (2 * kAxisBits);
  const std::uint64_t y = (self.key >> kAxisBits) & kAxisMax;
  const std::uint64_t z = self.key & kAxisMax;
  const std::uint64_t z_low = z > 0 ? z - 1 : z;
  const std::uint64_t z_high = z < kAxisMax ? z + 1 : z;
  // Own column first, found by walking out from the entry itself: on a surface the neighbours
  // are nearly always there.
  auto own_begin = entries_.begin() + static_cast<std::ptrdiff_t>(entry);
  while (own_begin != entries_.begin() && std::prev(own_begin)->key >= key(x, y, z_low)) {
    --own_begin;
  }
  auto own_end = entries_.begin() + static_cast<std::ptrdiff_t>(entry) + 1;
  while (own_end != entries_.end() && own_end->key <= key(x, y, z_high)) {
    ++own_end;
  }
  if (count(own_begin, own_end)) {
    return found;
  }
  const auto by_key = [](const Entry& e, std::uint64_t k) { return e.key < k; };
  for (std::uint64_t cx = (x > 0 ? x - 1 : x); cx <= std::min<std::uint64_t>(x + 1, kAxisMax);
       ++cx) {
    for (std::uint64_t cy = (y > 0 ? y - 1 : y); cy <= std::min<std::uint64_t>(y + 1, kAxisMax);
         ++cy) {
      if (cx == x && cy == y) {
        continue;
      }
      const std::uint64_t high = key(cx, cy, z_high);
      const auto begin =
          std::lower_bound(entries_.begin(), entries_.end(), key(cx, cy, z_low), by_key);
      auto end = begin;
      while (end != entries_.end() && end->key <= high) {
        ++end;
      }
      if (count(begin, end)) {
        return found;
      }
    }
  }
  return found;
}

void IsolatedReturnFilter::apply(std::vector<Point3f>& points) {
  if (min_neighbors_ <= 0 || points.empty()) {
    return;
  }
  const double inverse_edge = 1.0 / static_cast<double>(radius_);
  entries_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point3f& p = points[i];
    entries_[i] =
        Entry{key(cellOf(p.x, inverse_edge), cellOf(p.y, inverse_edge), cellOf(p.z, inverse_edge)),
              static_cast<std::uint32_t>(i)};
  }
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.key < b.key; });
  keep_.assign(points.size(), 0);
  for (std::size_t e = 0; e < entries_.size(); ++e) {
    keep_[entries_[e].index] = countNeighbours(e, points) >= min_neighbors_ ? 1 : 0;
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (keep_[i] != 0) {
      points[kept++] = points[i];
    }
  }
  points.resize(kept);
}

}  // namespace orchard_nav::perception::detail
