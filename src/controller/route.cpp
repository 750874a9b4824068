#include "orchard_nav/controller/route.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchard_nav::controller {
namespace {

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double norm(Vec2 a) { return std::hypot(a.x, a.y); }
Vec2 unit(Vec2 a) {
  const double n = norm(a);
  return {a.x / n, a.y / n};
}

}  // namespace

Route::Route(Mission mission, double v_nom, double max_speed) : mission_(std::move(mission)) {
  if (!std::isfinite(v_nom) || !std::isfinite(max_speed) || !(v_nom > 0.0) || v_nom > max_speed) {
    throw std::invalid_argument("Route: expected 0 < v_nom <= max_speed");
  }
  const std::size_t n = mission_.size();
  arc_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    arc_[i] = arc_[i - 1] + norm(sub(position(i), position(i - 1)));
  }

  next_stop_.assign(n, n - 1);
  for (std::size_t i = n; i-- > 0;) {
    const bool stop = i == n - 1 || mission_[i].speed == 0.0;
    next_stop_[i] = stop ? i : next_stop_[i + 1];
  }

  tangent_.assign(n, Vec2{});
  for (std::size_t i = 0; i < n; ++i) {
    // Mission guarantees consecutive positions are distinct, so each direction is defined.
    const bool has_in = i > 0;
    const bool has_out = i + 1 < n;
    if (!has_in && !has_out) {
      tangent_[i] = {std::cos(mission_[i].pose.theta), std::sin(mission_[i].pose.theta)};
      continue;
    }
    const Vec2 in = has_in ? unit(sub(position(i), position(i - 1))) : Vec2{};
    const Vec2 out = has_out ? unit(sub(position(i + 1), position(i))) : Vec2{};
    const Vec2 sum{in.x + out.x, in.y + out.y};
    tangent_[i] = norm(sum) > 1e-9 ? unit(sum) : out;
  }

  approach_speed_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double v = mission_[i].speed;
    if (v == 0.0) v = (i > 0 && mission_[i - 1].speed > 0.0) ? mission_[i - 1].speed : v_nom;
    approach_speed_[i] = std::min(v, max_speed);
  }
}

PolylineProjection Route::project(Vec2 query, std::size_t first_segment, std::size_t end_index,
                                  double max_arc) const {
  PolylineProjection best;
  best.segment = end_index;
  best.point = position(end_index);
  best.arc = arc_[end_index];
  best.distance = norm(sub(query, best.point));
  bool searched = false;
  for (std::size_t j = first_segment; j < end_index && arc_[j] <= max_arc; ++j) {
    const Vec2 a = position(j);
    const Vec2 ab = sub(position(j + 1), a);
    const double len2 = dot(ab, ab);
    const double t = std::clamp(dot(sub(query, a), ab) / len2, 0.0, 1.0);
    const Vec2 p{a.x + t * ab.x, a.y + t * ab.y};
    const double d = norm(sub(query, p));
    if (!searched || d <= best.distance) {
      best = {j, t, p, arc_[j] + t * (arc_[j + 1] - arc_[j]), d};
      searched = true;
    }
  }
  return best;
}

Vec2 Route::lookaheadPoint(const PolylineProjection& from, std::size_t end_index, Vec2 center,
                           double lookahead) const {
  const double l2 = lookahead * lookahead;
  Vec2 a = from.point;
  if (dot(sub(a, center), sub(a, center)) >= l2) return a;
  for (std::size_t j = from.segment; j < end_index; ++j) {
    const Vec2 b = position(j + 1);
    const Vec2 f = sub(a, center);
    if (dot(sub(b, center), sub(b, center)) >= l2) {
      // a inside, b outside the circle: the root of |f + u g|^2 = L^2 in [0, 1].
      const Vec2 g = sub(b, a);
      const double gg = dot(g, g);
      const double fg = dot(f, g);
      const double disc = std::max(fg * fg - gg * (dot(f, f) - l2), 0.0);
      const double u = std::clamp((-fg + std::sqrt(disc)) / gg, 0.0, 1.0);
      return {a.x + u * g.x, a.y + u * g.y};
    }
    a = b;
  }
  return position(end_index);
}

std::size_t Route::firstWaypointAhead(Vec2 query) const {
  if (size() == 1) return 0;
  const PolylineProjection p = project(query, 0, size() - 1, arc_.back());
  if (p.segment == 0 && p.t == 0.0) return 0;
  return p.segment + 1;
}

}  // namespace orchard_nav::controller
