#include "orchard_nav/planner/fused_obstacle_map.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace orchard_nav::planner {
namespace {

/// The OctoMap keys are taken relative to an anchor (so odometry coordinates of any size stay
/// inside OctoMap's +-3276.8 m key range at 0.1 m), moved to the sensor when it is this far
/// from it [m].
constexpr double kReanchorDistance = 1000.0;

/// The tree is rebuilt from the occupied cells when it may hold this many times more leaves.
constexpr std::size_t kCompactionFactor = 8;

/// Angular bins of the ray buffer (a 2048-column LiDAR puts about one column in each).
constexpr int kBearingBins = 2048;
constexpr double kTwoPi = 2.0 * M_PI;

double wrapAngle(double a) {
  while (a > M_PI) a -= kTwoPi;
  while (a < -M_PI) a += kTwoPi;
  return a;
}

int bearingBin(double bearing) {
  const int b = static_cast<int>(std::floor((bearing + M_PI) / kTwoPi * kBearingBins));
  return ((b % kBearingBins) + kBearingBins) % kBearingBins;
}

void requireSetting(bool ok, const char* name, const std::string& expected, double value) {
  if (!ok) {
    throw std::invalid_argument("fused map setting '" + std::string(name) + "' must be " +
                                expected + " (got " + std::to_string(value) + ")");
  }
}

/// One cloud point on its way into the map: the cell it hits and its sub-grid position.
struct Hit {
  /// Sort key: the cell's key in the high 32 bits, then the low 16 bits of the sub-grid x and y
  /// (equal sub-grid positions of one cell are equal there, so sorting groups cells, and within
  /// a cell, duplicates).
  std::uint64_t order;
  octomap::OcTreeKey key;
  float x, y, z;
};

/// One ray of the cloud, from the sensor to an obstacle point.
struct Ray {
  float bearing;  ///< [rad], (-pi, pi]
  float range;    ///< planar length [m]
  float z;        ///< height of the end point [m]
};

}  // namespace

void FusedMapSettings::validate() const {
  requireSetting(std::isfinite(resolution) && resolution >= 0.02 && resolution <= 1.0, "resolution",
                 "in [0.02, 1]", resolution);
  requireSetting(std::isfinite(window_radius) && window_radius >= 1.0 && window_radius <= 1000.0,
                 "window_radius", "in [1, 1000]", window_radius);
  requireSetting(prob_hit > 0.5 && prob_hit < 1.0, "prob_hit", "in (0.5, 1)", prob_hit);
  requireSetting(prob_miss > 0.0 && prob_miss < 0.5, "prob_miss", "in (0, 0.5)", prob_miss);
  requireSetting(clamp_min > 0.0 && clamp_min < 0.5, "clamp_min", "in (0, 0.5)", clamp_min);
  requireSetting(clamp_max > 0.5 && clamp_max < 1.0, "clamp_max", "in (0.5, 1)", clamp_max);
  requireSetting(point_spacing > 0.0 && point_spacing <= resolution, "point_spacing",
                 "in (0, resolution]", point_spacing);
  requireSetting(std::isfinite(miss_height_tolerance) && miss_height_tolerance >= 0.0,
                 "miss_height_tolerance", "finite and >= 0", miss_height_tolerance);
}

struct FusedObstacleMap::Impl {
  /// What the map keeps of an occupied cell besides its log-odds (which the OcTree holds).
  struct Cell {
    float z_low = 0.0f, z_high = 0.0f;  ///< height range of the last cloud's hits [m]
    std::vector<Eigen::Vector2d> points;
  };
  explicit Impl(double resolution) : tree(resolution) {}
  octomap::OcTree tree;
  std::unordered_map<octomap::OcTreeKey, Cell, octomap::OcTreeKey::KeyHash> cells;
  std::vector<Hit> hits;       ///< this cloud's hits, sorted by cell
  std::vector<int> ray_start;  ///< CSR over the bearing bins
  std::vector<Ray> rays;
  std::vector<octomap::OcTreeKey> hit_keys, miss_keys;
  /// Leaves created since the tree was last rebuilt (an upper bound on its leaves).
  std::size_t leaves = 0;
};

FusedObstacleMap::FusedObstacleMap(const FusedMapSettings& settings)
    : settings_((settings.validate(), settings)),
      impl_(std::make_unique<Impl>(settings.resolution)) {
  octomap::OcTree& tree = impl_->tree;
  tree.setProbHit(settings_.prob_hit);
  tree.setProbMiss(settings_.prob_miss);
  tree.setClampingThresMin(settings_.clamp_min);
  tree.setClampingThresMax(settings_.clamp_max);
  tree.setOccupancyThres(0.5);
}

FusedObstacleMap::~FusedObstacleMap() = default;

void FusedObstacleMap::clear() {
  anchored_ = false;
  impl_->leaves = 0;
  impl_->tree.clear();
  impl_->cells.clear();
  points_.clear();
}

std::size_t FusedObstacleMap::occupiedCells() const { return impl_->cells.size(); }

double FusedObstacleMap::occupancy(const Eigen::Vector2d& p) const {
  octomap::OcTreeKey key;
  if (!impl_->tree.coordToKeyChecked(p.x() - anchor_.x(), p.y() - anchor_.y(),
                                     0.5 * settings_.resolution, key)) {
    return 0.0;
  }
  const octomap::OcTreeNode* node = impl_->tree.search(key);
  return node != nullptr ? node->getOccupancy() : 0.0;
}

void FusedObstacleMap::reanchor(const Eigen::Vector2d& near) {
  Impl& m = *impl_;
  const double res = settings_.resolution;
  const Eigen::Vector2d anchor = (near / res).array().round() * res;
  octomap::OcTree& tree = m.tree;
  std::vector<std::pair<Eigen::Vector2d, float>> log_odds;
  log_odds.reserve(m.cells.size());
  for (const auto& [key, cell] : m.cells) {
    const octomap::point3d c = tree.keyToCoord(key);
    const octomap::OcTreeNode* node = tree.search(key);
    log_odds.emplace_back(Eigen::Vector2d(c.x() + anchor_.x(), c.y() + anchor_.y()),
                          node != nullptr ? node->getLogOdds() : 0.0f);
  }
  decltype(m.cells) cells;
  tree.clear();
  std::size_t i = 0;
  for (auto& [key, cell] : m.cells) {
    const Eigen::Vector2d c = log_odds[i].first - anchor;
    const float value = log_odds[i++].second;
    octomap::OcTreeKey moved;
    if (!tree.coordToKeyChecked(c.x(), c.y(), 0.5 * res, moved)) continue;
    tree.setNodeValue(moved, value, /*lazy_eval=*/true);
    cells.emplace(moved, std::move(cell));
  }
  m.cells.swap(cells);
  m.leaves = m.cells.size();
  anchor_ = anchor;
  anchored_ = true;
}

void FusedObstacleMap::integrate(const std::vector<Eigen::Vector3f>& points,
                                 const Eigen::Vector3d& sensor) {
  if (!sensor.allFinite()) throw std::invalid_argument("FusedObstacleMap: sensor not finite");
  if (!anchored_ || (sensor.head<2>() - anchor_).cwiseAbs().maxCoeff() > kReanchorDistance) {
    reanchor(sensor.head<2>());
  }
  Impl& m = *impl_;
  octomap::OcTree& tree = m.tree;
  const double res = settings_.resolution;
  const double half = 0.5 * res;
  const double slice_z = half;  // the one z slice of the planar map
  centre_ = sensor.head<2>();
  const Eigen::Vector2d lo = windowLow(), hi = windowHigh();
  const auto in_window = [&](double x, double y) {
    return x >= lo.x() && x <= hi.x() && y >= lo.y() && y <= hi.y();
  };

  // 1. Hits and rays of this cloud.
  m.hits.clear();
  m.rays.clear();
  m.ray_start.assign(kBearingBins + 1, 0);
  const double inv_spacing = 1.0 / settings_.point_spacing;
  for (const Eigen::Vector3f& q : points) {
    if (!q.allFinite() || !in_window(q.x(), q.y())) continue;
    Hit h;
    if (!tree.coordToKeyChecked(q.x() - anchor_.x(), q.y() - anchor_.y(), slice_z, h.key)) continue;
    const auto qx = static_cast<std::int64_t>(std::floor(q.x() * inv_spacing));
    const auto qy = static_cast<std::int64_t>(std::floor(q.y() * inv_spacing));
    h.order =
        static_cast<std::uint64_t>(h.key[0]) << 48 | static_cast<std::uint64_t>(h.key[1]) << 32 |
        static_cast<std::uint64_t>(qx & 0xffff) << 16 | static_cast<std::uint64_t>(qy & 0xffff);
    h.x = q.x();
    h.y = q.y();
    h.z = q.z();
    m.hits.push_back(h);
    const double dx = q.x() - sensor.x(), dy = q.y() - sensor.y();
    const float bearing = static_cast<float>(std::atan2(dy, dx));
    m.rays.push_back({bearing, static_cast<float>(std::hypot(dx, dy)), q.z()});
    ++m.ray_start[static_cast<std::size_t>(bearingBin(bearing)) + 1];
  }
  for (int b = 0; b < kBearingBins; ++b) m.ray_start[b + 1] += m.ray_start[b];
  {
    std::vector<Ray> sorted(m.rays.size());
    std::vector<int> fill(m.ray_start.begin(), m.ray_start.end() - 1);
    for (const Ray& r : m.rays) sorted[static_cast<std::size_t>(fill[bearingBin(r.bearing)]++)] = r;
    m.rays.swap(sorted);
  }
  std::sort(m.hits.begin(), m.hits.end(),
            [](const Hit& a, const Hit& b) { return a.order < b.order; });

  // 2. Misses: occupied cells not hit now that a ray of this cloud passed through.
  m.hit_keys.clear();
  for (std::size_t i = 0; i < m.hits.size(); ++i) {
    if (i == 0 || !(m.hits[i].key == m.hits[i - 1].key)) m.hit_keys.push_back(m.hits[i].key);
  }
  const auto is_hit = [&](const octomap::OcTreeKey& k) {
    return std::binary_search(m.hit_keys.begin(), m.hit_keys.end(), k,
                              [](const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) {
                                return a[0] != b[0] ? a[0] < b[0] : a[1] < b[1];
                              });
  };
  m.miss_keys.clear();
  const double tol = settings_.miss_height_tolerance;
  for (const auto& [key, cell] : m.cells) {
    if (is_hit(key)) continue;
    const octomap::point3d c3 = tree.keyToCoord(key);
    const Eigen::Vector2d c(c3.x() + anchor_.x() - sensor.x(), c3.y() + anchor_.y() - sensor.y());
    if (c.cwiseAbs().maxCoeff() <= half) continue;  // the sensor is inside the cell
    const double centre_bearing = std::atan2(c.y(), c.x());
    const double centre_range = c.norm();
    double d_min = 0.0, d_max = 0.0, far = 0.0;
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector2d v =
          c + Eigen::Vector2d(corner & 1 ? half : -half, corner & 2 ? half : -half);
      const double d = wrapAngle(std::atan2(v.y(), v.x()) - centre_bearing);
      d_min = std::min(d_min, d);
      d_max = std::max(d_max, d);
      far = std::max(far, v.norm());
    }
    const int b_first = bearingBin(centre_bearing + d_min);
    const int b_count =
        (bearingBin(centre_bearing + d_max) - b_first + kBearingBins) % kBearingBins;
    bool seen_through = false;
    for (int k = 0; k <= b_count && !seen_through; ++k) {
      const int b = (b_first + k) % kBearingBins;
      for (int i = m.ray_start[b]; i < m.ray_start[b + 1]; ++i) {
        const Ray& r = m.rays[static_cast<std::size_t>(i)];
        if (r.range <= far) continue;
        const double d = wrapAngle(r.bearing - centre_bearing);
        if (d < d_min || d > d_max) continue;
        const double z = sensor.z() + (r.z - sensor.z()) * centre_range / r.range;
        if (z >= cell.z_low - tol && z <= cell.z_high + tol) {
          seen_through = true;
          break;
        }
      }
    }
    if (seen_through) m.miss_keys.push_back(key);
  }

  // 3. Log-odds updates (OctoMap clamps), then the per-cell points and heights of the hits.
  for (const octomap::OcTreeKey& k : m.miss_keys) tree.updateNode(k, false, /*lazy_eval=*/true);
  for (std::size_t i = 0; i < m.hits.size();) {
    const octomap::OcTreeKey key = m.hits[i].key;
    tree.updateNode(key, true, /*lazy_eval=*/true);
    const auto [entry, inserted] = m.cells.try_emplace(key);
    if (inserted) ++m.leaves;
    Impl::Cell& cell = entry->second;
    cell.points.clear();
    cell.z_low = cell.z_high = m.hits[i].z;
    for (; i < m.hits.size() && m.hits[i].key == key; ++i) {
      const Hit& h = m.hits[i];
      cell.z_low = std::min(cell.z_low, h.z);
      cell.z_high = std::max(cell.z_high, h.z);
      const bool new_sub = i == 0 || m.hits[i - 1].order != h.order;
      if (new_sub) cell.points.emplace_back(h.x, h.y);
    }
  }

  // 4. Window and free cells out; the occupied points out.
  points_.clear();
  for (auto it = m.cells.begin(); it != m.cells.end();) {
    const octomap::point3d c = tree.keyToCoord(it->first);
    const octomap::OcTreeNode* node = tree.search(it->first);
    if (node == nullptr || !tree.isNodeOccupied(node) ||
        !in_window(c.x() + anchor_.x(), c.y() + anchor_.y())) {
      it = m.cells.erase(it);
      continue;
    }
    points_.insert(points_.end(), it->second.points.begin(), it->second.points.end());
    ++it;
  }
  // Cells that turned free or left the window keep their leaf (a free leaf is the hysteresis
  // against flicker); the tree is rebuilt from the occupied cells when such leaves dominate.
  // (OcTree::deleteNode is not used: Debian's liboctomap 1.9 asserts on it, since a parent
  // left without children keeps its child array.)
  if (m.leaves > kCompactionFactor * std::max<std::size_t>(m.cells.size(), 1000)) {
    reanchor(anchor_);
  }
}

}  // namespace orchard_nav::planner
