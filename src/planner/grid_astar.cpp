#include "orchard_nav/planner/grid_astar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace orchard_nav::planner {
namespace {

constexpr float kSqrt2 = 1.41421356f;

float octile(const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
  const int dx = std::abs(a.x() - b.x());
  const int dy = std::abs(a.y() - b.y());
  return static_cast<float>(std::max(dx, dy)) + (kSqrt2 - 1.0f) * std::min(dx, dy);
}

struct OpenEntry {
  float f;
  int index;
  bool operator>(const OpenEntry& o) const { return f > o.f; }
};

/// Calls visit(clearance of the cell) for the cells a to b passes, sampled at a quarter cell,
/// skipping the start and goal cells (the robot and the goal may sit in the inflation), until
/// visit returns false; returns whether it never did.
template <class Visit>
bool forEachCellOnLine(const InflatedOccupancy& grid, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b, const Eigen::Vector2i& start_cell,
                       const Eigen::Vector2i& goal_cell, Visit visit) {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.25 * grid.resolution()))));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2i c = grid.cellOf(a + (b - a) * (static_cast<double>(k) / steps));
    if (c == start_cell || c == goal_cell) continue;
    if (!visit(grid.clearance(c))) return false;
  }
  return true;
}

}  // namespace

bool GridAStar::lineFree(const InflatedOccupancy& grid, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b, const Eigen::Vector2i& start_cell,
                         const Eigen::Vector2i& goal_cell, double bound) {
  return forEachCellOnLine(grid, a, b, start_cell, goal_cell,
                           [bound](double clearance) { return clearance >= bound; });
}

std::optional<std::vector<Eigen::Vector2d>> GridAStar::search(const InflatedOccupancy& grid,
                                                              const Eigen::Vector2d& start,
                                                              const Eigen::Vector2d& goal,
                                                              int preferred_side,
                                                              double hard_clearance) {
  expansions_ = 0;
  if (!start.allFinite() || !goal.allFinite()) return std::nullopt;
  const Eigen::Vector2i s = grid.cellOf(start);
  const Eigen::Vector2i t = grid.cellOf(goal);
  if (!grid.inside(s) || !grid.inside(t)) return std::nullopt;

  const int w = grid.width();
  const std::size_t n = static_cast<std::size_t>(w) * grid.height();
  // The window follows the robot and its size varies by a cell: grow only (a stale stamp from a
  // grid of another width never equals the new generation).
  if (stamp_.size() < n) {
    g_.resize(n);
    parent_.resize(n);
    closed_.resize(n);
    stamp_.resize(n, 0);
  }
  if (search_ == std::numeric_limits<std::uint32_t>::max()) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    search_ = 0;
  }
  ++search_;
  // First touch of a cell in this search: unvisited.
  auto touch = [this](int i) {
    if (stamp_[i] == search_) return;
    stamp_[i] = search_;
    g_[i] = std::numeric_limits<float>::infinity();
    parent_[i] = -1;
    closed_[i] = 0;
  };
  auto index = [w](const Eigen::Vector2i& c) { return c.y() * w + c.x(); };
  const double inflation = grid.inflationRadius();
  const bool two_tier = hard_clearance < inflation;
  const double hard =
      two_tier ? std::min({hard_clearance, grid.clearance(s), grid.clearance(t)}) : inflation;
  auto passable = [&](const Eigen::Vector2i& c) {
    return grid.inside(c) && (c == s || c == t || grid.clearance(c) >= hard);
  };
  // Cost factor of entering a cell: 1 when free, up to 1 + kMarginPenalty at the hard bound.
  auto marginFactor = [&](const Eigen::Vector2i& c) {
    const double cl = grid.clearance(c);
    if (!two_tier || cl >= inflation) return 1.0f;
    const double intrusion = std::clamp((inflation - cl) / (inflation - hard), 0.0, 1.0);
    return 1.0f + kMarginPenalty * static_cast<float>(intrusion);
  };

  const Eigen::Vector2d chord = goal - start;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
  touch(index(s));
  g_[index(s)] = 0.0f;
  open.push({octile(s, t), index(s)});
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool found = false;
  while (!open.empty()) {
    const int cur = open.top().index;
    open.pop();
    if (closed_[cur] != 0) continue;
    closed_[cur] = 1;
    ++expansions_;
    if (cur == index(t)) {
      found = true;
      break;
    }
    const Eigen::Vector2i c(cur % w, cur / w);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2i nb(c.x() + kDx[k], c.y() + kDy[k]);
      if (!passable(nb)) continue;
      // No corner cutting: a diagonal move needs both orthogonal neighbours passable.
      if (k >= 4 && (!passable({c.x() + kDx[k], c.y()}) || !passable({c.x(), c.y() + kDy[k]}))) {
        continue;
      }
      const int ni = index(nb);
      touch(ni);
      float step = (k < 4 ? 1.0f : kSqrt2) * marginFactor(nb);
      if (preferred_side != 0) {
        const Eigen::Vector2d c_nb = grid.centreOf(nb) - start;
        const double side = chord.x() * c_nb.y() - chord.y() * c_nb.x();
        if (side * preferred_side < 0.0) step *= 1.5f;
      }
      const float g = g_[cur] + step;
      if (g < g_[ni]) {
        g_[ni] = g;
        parent_[ni] = cur;
        open.push({g + octile(nb, t), ni});
      }
    }
  }
  if (!found) return std::nullopt;

  std::vector<Eigen::Vector2d> cells;
  std::vector<double> cell_clearance;  // capped at the inflation radius; s and t do not count
  for (int i = index(t); i != -1; i = parent_[i]) {
    const Eigen::Vector2i c(i % w, i / w);
    cells.push_back(grid.centreOf(c));
    cell_clearance.push_back(c == s || c == t ? inflation : std::min(inflation, grid.clearance(c)));
  }
  std::reverse(cells.begin(), cells.end());
  std::reverse(cell_clearance.begin(), cell_clearance.end());
  cells.front() = start;
  cells.back() = goal;

  // Line-of-sight shortcuts: from each kept vertex jump as far ahead as stays visible, never
  // closer to an obstacle than the least clearance of the grid cells the shortcut replaces.
  std::vector<Eigen::Vector2d> path{cells.front()};
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    std::size_t j = i + 1;
    double bound = std::min(cell_clearance[i], cell_clearance[j]);
    while (j + 1 < cells.size()) {
      const double next_bound = std::min(bound, cell_clearance[j + 1]);
      if (!lineFree(grid, cells[i], cells[j + 1], s, t, next_bound)) break;
      bound = next_bound;
      ++j;
    }
    path.push_back(cells[j]);
    i = j;
  }
  return path;
}

bool GridAStar::polylineClear(const InflatedOccupancy& grid,
                              const std::vector<Eigen::Vector2d>& path, double bound) {
  if (path.size() < 2) return false;
  const Eigen::Vector2i s = grid.cellOf(path.front());
  const Eigen::Vector2i t = grid.cellOf(path.back());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!lineFree(grid, path[i], path[i + 1], s, t, bound)) return false;
  }
  return true;
}

double GridAStar::polylineClearance(const InflatedOccupancy& grid,
                                    const std::vector<Eigen::Vector2d>& path) {
  double least = grid.inflationRadius();
  if (path.size() < 2) return least;
  const Eigen::Vector2i s = grid.cellOf(path.front());
  const Eigen::Vector2i t = grid.cellOf(path.back());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    forEachCellOnLine(grid, path[i], path[i + 1], s, t, [&least](double clearance) {
      least = std::min(least, clearance);
      return true;
    });
  }
  return least;
}

int GridAStar::sideOf(const std::vector<Eigen::Vector2d>& path) {
  if (path.size() < 3) return 0;
  const Eigen::Vector2d chord = path.back() - path.front();
  double extreme = 0.0;
  for (const auto& p : path) {
    const Eigen::Vector2d d = p - path.front();
    const double c = chord.x() * d.y() - chord.y() * d.x();
    if (std::abs(c) > std::abs(extreme)) extreme = c;
  }
  return extreme > 1e-9 ? 1 : (extreme < -1e-9 ? -1 : 0);
}

}  // namespace orchard_nav::planner
