#include "orchard_nav/evaluation/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace orchard_nav::evaluation {

Polyline::Polyline(std::vector<Point2> vertices) {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const auto& p = vertices[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("Polyline: vertex " + std::to_string(i) + " is not finite");
    }
    if (vertices_.empty() || p.x != vertices_.back().x || p.y != vertices_.back().y) {
      vertices_.push_back(p);
    }
  }
  if (vertices_.size() < 2) {
    throw std::invalid_argument("Polyline: expected at least 2 distinct vertices, got " +
                                std::to_string(vertices_.size()));
  }
  cumulative_.assign(1, 0.0);
  for (std::size_t i = 1; i < vertices_.size(); ++i) {
    cumulative_.push_back(cumulative_.back() + std::hypot(vertices_[i].x - vertices_[i - 1].x,
                                                          vertices_[i].y - vertices_[i - 1].y));
  }
}

PathProjection Polyline::project(double x, double y) const {
  PathProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < vertices_.size(); ++i) {
    const Point2& a = vertices_[i];
    const Point2& b = vertices_[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double u = std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0);
    const double fx = a.x + u * dx, fy = a.y + u * dy;
    const double d2 = (x - fx) * (x - fx) + (y - fy) * (y - fy);
    if (d2 < best_d2) {
      best_d2 = d2;
      const double len = std::sqrt(len2);
      const double cross = dx * (y - fy) - dy * (x - fx);
      best.lateral = (cross < 0.0 ? -1.0 : 1.0) * std::sqrt(d2);
      best.station = cumulative_[i] + u * len;
      best.heading = std::atan2(dy, dx);
      best.segment = i;
      best.foot = {fx, fy};
    }
  }
  return best;
}

}  // namespace orchard_nav::evaluation
