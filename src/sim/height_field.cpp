#include "orchard_nav/sim/height_field.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace orchard_nav::sim {
namespace {

constexpr double kMinMarchStep = 0.005;       // [m] keeps grazing rays from crawling
constexpr double kBisectionTolerance = 1e-5;  // [m] in t
constexpr double kGapTolerance = 1e-7;        // [m] vertical
constexpr int kMaxMarchSteps = 10000;
constexpr int kMaxRefineSteps = 60;

// The crossing of f in the bracket f(lo) > 0 ≥ f(hi), by regula falsi with the Illinois
// modification (the retained end's value is halved when the same end is kept twice), which
// converges superlinearly on the smooth gap function; every iterate stays in the bracket.
template <class Gap>
double refineCrossing(const Gap& gap, double lo, double f_lo, double hi, double f_hi) {
  int kept = 0;  // +1: lo kept last time, −1: hi kept
  for (int i = 0; i < kMaxRefineSteps && hi - lo > kBisectionTolerance; ++i) {
    double t = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    if (!(t > lo && t < hi)) {
      t = 0.5 * (lo + hi);
    }
    const double f = gap(t);
    if (std::abs(f) < kGapTolerance) {
      return t;
    }
    if (f > 0.0) {
      lo = t;
      f_lo = f;
      if (kept == -1) {
        f_hi *= 0.5;
      }
      kept = -1;
    } else {
      hi = t;
      f_hi = f;
      if (kept == 1) {
        f_lo *= 0.5;
      }
      kept = 1;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

HeightField::HeightField(double base_height, double slope_x, double slope_y,
                         std::vector<GroundWave> waves)
    : base_height_(base_height), slope_x_(slope_x), slope_y_(slope_y), waves_(std::move(waves)) {
  if (!std::isfinite(base_height_) || !std::isfinite(slope_x_) || !std::isfinite(slope_y_)) {
    throw std::invalid_argument("HeightField: base height and slopes must be finite");
  }
  for (std::size_t i = 0; i < waves_.size(); ++i) {
    const GroundWave& w = waves_[i];
    if (!std::isfinite(w.amplitude) || !std::isfinite(w.kx) || !std::isfinite(w.ky) ||
        !std::isfinite(w.phase)) {
      throw std::invalid_argument("HeightField: wave " + std::to_string(i) +
                                  " has a non-finite value");
    }
    undulation_bound_ += std::abs(w.amplitude);
  }
}

double HeightField::height(double x, double y) const {
  double h = base_height_ + slope_x_ * x + slope_y_ * y;
  for (const GroundWave& w : waves_) {
    h += w.amplitude * std::sin(w.kx * x + w.ky * y + w.phase);
  }
  return h;
}

Eigen::Vector2d HeightField::gradient(double x, double y) const {
  Eigen::Vector2d g(slope_x_, slope_y_);
  for (const GroundWave& w : waves_) {
    const double c = w.amplitude * std::cos(w.kx * x + w.ky * y + w.phase);
    g.x() += c * w.kx;
    g.y() += c * w.ky;
  }
  return g;
}

Eigen::Vector3d HeightField::normal(double x, double y) const {
  const Eigen::Vector2d g = gradient(x, y);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
}

std::optional<SurfaceHit> HeightField::intersect(const Ray& ray, double t_min, double t_max) const {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  const auto gap = [&](double t) {
    return o.z() + t * d.z() - height(o.x() + t * d.x(), o.y() + t * d.y());
  };

  // Window where the plane part ℓ(t) = ℓ0 + ℓ1·t is within ±A of zero.
  const double l0 = o.z() - (base_height_ + slope_x_ * o.x() + slope_y_ * o.y());
  const double l1 = d.z() - (slope_x_ * d.x() + slope_y_ * d.y());
  const double a = undulation_bound_;
  double t_lo = t_min;
  double t_hi = t_max;
  if (l1 < 0.0) {
    t_lo = std::max(t_lo, (l0 - a) / -l1);
    t_hi = std::min(t_hi, (l0 + a) / -l1);
  } else if (l1 > 0.0) {
    t_hi = std::min(t_hi, (a - l0) / l1);
  } else if (l0 > a) {
    return std::nullopt;
  }
  if (!(t_lo <= t_hi) || gap(t_min) <= 0.0) {
    return std::nullopt;  // no crossing possible, or the ray starts under the ground
  }
  if (waves_.empty() || a == 0.0) {
    // A plane: f = ℓ exactly, one crossing at ℓ0 / −ℓ1 when descending relative to it.
    if (!(l1 < 0.0)) {
      return std::nullopt;
    }
    const double t_hit = l0 / -l1;
    if (t_hit <= t_min || t_hit >= t_max) {
      return std::nullopt;
    }
    return SurfaceHit{t_hit, normal(o.x() + t_hit * d.x(), o.y() + t_hit * d.y())};
  }
  if (!(t_lo < t_hi)) {
    return std::nullopt;
  }

  double lipschitz = std::abs(l1);
  for (const GroundWave& w : waves_) {
    lipschitz += std::abs(w.amplitude) * std::abs(w.kx * d.x() + w.ky * d.y());
  }
  lipschitz = std::max(lipschitz, 1e-9);

  double t = t_lo;
  double f = gap(t);
  if (f <= 0.0) {
    // Only possible as an exact crossing at t_lo, since f ≥ ℓ − A > 0 before it.
    return SurfaceHit{t, normal(o.x() + t * d.x(), o.y() + t * d.y())};
  }
  for (int step = 0; step < kMaxMarchSteps && f > 0.0; ++step) {
    if (t >= t_hi) {
      return std::nullopt;
    }
    const double t_next = std::min(t + std::max(f / lipschitz, kMinMarchStep), t_hi);
    const double f_next = gap(t_next);
    if (f_next <= 0.0) {
      const double t_hit = refineCrossing(gap, t, f, t_next, f_next);
      if (t_hit <= t_min || t_hit >= t_max) {
        return std::nullopt;
      }
      return SurfaceHit{t_hit, normal(o.x() + t_hit * d.x(), o.y() + t_hit * d.y())};
    }
    t = t_next;
    f = f_next;
  }
  return std::nullopt;
}

}  // namespace orchard_nav::sim
