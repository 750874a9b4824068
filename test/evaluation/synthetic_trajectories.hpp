// Synthetic trajectories with closed-form answers, shared by the evaluation tests.
#pragma once

#include <cmath>
#include <functional>

#include "orchard_nav/evaluation/trajectory.hpp"

namespace orchard_nav::evaluation::test {

/// x = v·t, y = f(x) sampled every dt on [0, t_end]; θ = atan(f'(x)), speed along the curve,
/// ω from dθ/dt by central differences (not used by the tests that need exact answers).
inline Trajectory graphTrajectory(double v, double t_end, double dt,
                                  const std::function<double(double)>& f,
                                  const std::function<double(double)>& df) {
  Trajectory tr;
  const int n = static_cast<int>(std::round(t_end / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    const double x = v * t;
    TrajectorySample s;
    s.t = t;
    s.x = x;
    s.y = f(x);
    s.theta = std::atan(df(x));
    s.v = v * std::sqrt(1.0 + df(x) * df(x));
    tr.push_back(s);
  }
  return tr;
}

/// Counter-clockwise circle of radius r about the origin at speed v: ω = v / r.
inline Trajectory circleTrajectory(double r, double v, double t_end, double dt) {
  Trajectory tr;
  const int n = static_cast<int>(std::round(t_end / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    const double phi = v * t / r;
    tr.push_back({t, r * std::sin(phi), r - r * std::cos(phi), phi, v, v / r});
  }
  return tr;
}

}  // namespace orchard_nav::evaluation::test
