#include "orchard_nav/planner/front_end.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace orchard_nav::planner {

Eigen::Vector2d pointAlongPolyline(const std::vector<Eigen::Vector2d>& polyline, double fraction) {
  if (polyline.empty()) throw std::invalid_argument("pointAlongPolyline: empty polyline");
  double total = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) total += (polyline[i] - polyline[i - 1]).norm();
  if (total <= 0.0) return polyline.front();
  double remaining = std::clamp(fraction, 0.0, 1.0) * total;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const double seg = (polyline[i] - polyline[i - 1]).norm();
    if (remaining <= seg && seg > 0.0) {
      return polyline[i - 1] + (polyline[i] - polyline[i - 1]) * (remaining / seg);
    }
    remaining -= seg;
  }
  return polyline.back();
}

FrontEnd::FrontEnd(double safe_distance, double resolution, double clearance_margin, bool two_tier,
                   bool side_hysteresis)
    : safe_distance_(safe_distance),
      resolution_(resolution),
      clearance_margin_(clearance_margin),
      two_tier_(two_tier),
      side_hysteresis_(side_hysteresis) {
  if (!(safe_distance > 0.0) || !(resolution >= 0.01 && resolution <= 10.0) ||
      !(clearance_margin >= 0.0)) {
    throw std::invalid_argument(
        "FrontEnd: safe_distance > 0, resolution in [0.01, 10], margin >= 0");
  }
}

void FrontEnd::setObstacles(const std::vector<Eigen::Vector2d>* points, const Eigen::Vector2d& lo,
                            const Eigen::Vector2d& hi) {
  points_ = points;
  lo_ = lo;
  hi_ = hi;
  built_ = false;
}

void FrontEnd::beginCycle(const Eigen::Vector2d& origin) {
  if (!current_detours_.empty()) previous_detours_ = std::move(current_detours_);
  current_detours_.clear();
  origin_ = origin;
  occupancy_.setQueryOffset(origin_);
}

const InflatedOccupancy& FrontEnd::occupancy() {
  if (!built_) {
    static const std::vector<Eigen::Vector2d> kNone;
    occupancy_.build(points_ != nullptr ? *points_ : kNone, lo_, hi_, resolution_,
                     safe_distance_ + clearance_margin_);
    occupancy_.setQueryOffset(origin_);
    built_ = true;
  }
  return occupancy_;
}

std::optional<std::vector<Eigen::Vector2d>> FrontEnd::reusableGuide(
    const InflatedOccupancy& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
    const Eigen::Vector2d& midpoint) const {
  const Eigen::Vector2d chord = b - a;
  const double chord2 = chord.squaredNorm();
  if (!(chord2 > 0.0)) return std::nullopt;
  for (const Detour& d : previous_detours_) {
    if ((d.midpoint - midpoint).norm() >= kReuseDistance || d.path.size() < 3) continue;
    std::vector<Eigen::Vector2d> guide{a};
    for (std::size_t i = 1; i + 1 < d.path.size(); ++i) {
      const Eigen::Vector2d v = d.path[i] - origin_;
      const double along = (v - a).dot(chord) / chord2;
      if (along > 0.0 && along < 1.0) guide.push_back(v);
    }
    guide.push_back(b);
    // Half a cell of slack: clearance is taken at cell centres, and the window's grid moves
    // with the robot, so the same guide measures up to half a cell differently cycle to cycle.
    const double bound =
        std::max(safe_distance_, std::min(d.clearance, grid.inflationRadius()) - 0.5 * resolution_);
    if (guide.size() >= 3 && GridAStar::polylineClear(grid, guide, bound)) {
      return guide;
    }
  }
  return std::nullopt;
}

FrontEndResult FrontEnd::run(const Eigen::Matrix2Xd& q, int fixed_front, int fixed_back,
                             const ObstacleIndex& obstacles, const std::vector<bool>& anchored,
                             const std::vector<bool>& forced) {
  FrontEndResult out;
  const int n = static_cast<int>(q.cols());
  std::vector<bool> colliding(n, false);
  // The collision set keeps the margin: control points closer than d_safe + margin get anchors,
  // so the optimised curve, which cuts inside its control polygon at a corner, still clears the
  // dense post-check at d_safe.
  const double collision_distance = safe_distance_ + clearance_margin_;
  for (int i = 0; i < n; ++i) {
    colliding[i] = obstacles.nearestDistance(q.col(i)) < collision_distance;
  }

  auto fail = [&out](FrontEndFailure kind, const std::string& why) {
    out.feasible = false;
    out.failure = kind;
    out.reason = why;
    out.anchors.clear();
    return out;
  };
  for (int i = fixed_front; i < n - fixed_back; ++i) {
    if (!forced.empty() && forced[i]) colliding[i] = true;
  }

  // Runs [a, b] of free-to-free index intervals enclosing colliding points not yet anchored,
  // merged when they overlap.
  std::vector<std::pair<int, int>> intervals;
  for (int i = fixed_front; i < n - fixed_back; ++i) {
    const bool needs = colliding[i] && (anchored.empty() || !anchored[i]);
    if (!needs) continue;
    int a = i - 1;
    while (a > 0 && colliding[a]) --a;
    int b = i + 1;
    while (b < n - 1 && colliding[b]) ++b;
    if (!intervals.empty() && a <= intervals.back().second) {
      intervals.back().second = std::max(intervals.back().second, b);
    } else {
      intervals.emplace_back(a, b);
    }
    i = b - 1;
  }
  if (intervals.empty()) return out;

  const InflatedOccupancy& grid = occupancy();
  for (auto [a, b] : intervals) {
    // Endpoints in inflated cells (free by the exact check but within the conservative margin)
    // are moved outwards along the control polygon while possible.
    while (a > 0 && grid.blocked(grid.cellOf(q.col(a)))) --a;
    while (b < n - 1 && grid.blocked(grid.cellOf(q.col(b)))) ++b;
    const Eigen::Vector2d mid = 0.5 * (q.col(a) + q.col(b)) + origin_;
    // The previous cycle's detour is memory like the side preference: both or neither.
    auto path = side_hysteresis_ ? reusableGuide(grid, q.col(a), q.col(b), mid) : std::nullopt;
    if (path) {
      ++out.reused_guides;
    } else {
      ++out.searches;
      // Prefer the side taken last cycle by a detour around the same place.
      int preferred = 0;
      for (const Detour& d : previous_detours_) {
        if (side_hysteresis_ && (d.midpoint - mid).norm() < kReuseDistance) preferred = d.side;
      }
      // Two-tier A*: the margin is kept where the row allows, given up (never below d_safe) only
      // in a gap narrower than 2 (d_safe + margin). Single tier: the whole inflation is a hard
      // bound.
      const double hard_clearance = two_tier_ ? safe_distance_ : safe_distance_ + clearance_margin_;
      path = astar_.search(grid, q.col(a), q.col(b), preferred, hard_clearance);
      out.expansions += astar_.lastExpansions();
    }
    if (!path) {
      std::ostringstream os;
      os << "no collision-free guiding path between control points " << a << " and " << b
         << " (blocked near x = " << mid.x() << ", y = " << mid.y() << ")";
      return fail(FrontEndFailure::kNoGuidePath, os.str());
    }
    for (int i = a + 1; i < b; ++i) {
      if (!colliding[i] || (!anchored.empty() && anchored[i])) continue;
      if (i < fixed_front || i >= n - fixed_back) continue;
      const double fraction = static_cast<double>(i - a) / (b - a);
      out.anchors.push_back({i, pointAlongPolyline(*path, fraction)});
    }
    std::vector<Eigen::Vector2d> in_plan_frame = *path;
    for (auto& v : in_plan_frame) v += origin_;
    current_detours_.push_back({mid, GridAStar::sideOf(*path), std::move(in_plan_frame),
                                GridAStar::polylineClearance(grid, *path)});
    out.guide_paths.push_back(std::move(*path));
    out.runs.emplace_back(a, b);
  }
  return out;
}

}  // namespace orchard_nav::planner
