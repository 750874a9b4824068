// In-process closed loop for the controller tests and benchmark: an ideal unicycle
// (x' = v cos(theta), y' = v sin(theta), theta' = omega) integrated exactly over each control
// period, with the pose recorded at finer sub-steps for closest-approach measurements.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "orchard_nav/controller/mission.hpp"
#include "orchard_nav/controller/track_controller.hpp"

namespace orchard_nav::controller::testing {

/// Exact unicycle motion with constant v and omega for dt seconds (a circular arc, or a line
/// when omega = 0).
inline Pose2D integrateUnicycle(const Pose2D& p, double v, double omega, double dt) {
  if (std::abs(omega) < 1e-12) {
    return {p.x + v * dt * std::cos(p.theta), p.y + v * dt * std::sin(p.theta), p.theta};
  }
  const double theta = p.theta + omega * dt;
  const double r = v / omega;
  return {p.x + r * (std::sin(theta) - std::sin(p.theta)),
          p.y - r * (std::cos(theta) - std::cos(p.theta)), wrapAngle(theta)};
}

/// Record of one closed-loop run.
struct Trace {
  std::vector<Pose2D> poses;      ///< every sub-step
  std::vector<Command> commands;  ///< one per control cycle
  bool finished = false;          ///< reached State::kFinished before the time limit
  double duration = 0.0;          ///< [s]
  double max_abs_kappa = 0.0;     ///< max |kappa| over the commands
};

/// Drives `controller` (mission already set) from `start` at `rate_hz` until Finished or
/// `t_max` seconds.
inline Trace runClosedLoop(TrackController& controller, const Pose2D& start, double t_max,
                           double rate_hz = 10.0, int substeps = 10) {
  Trace trace;
  const double dt = 1.0 / rate_hz;
  Pose2D pose = start;
  trace.poses.push_back(pose);
  double t = 0.0;
  for (; t < t_max; t += dt) {
    const Command c = controller.update(pose, t);
    trace.commands.push_back(c);
    trace.max_abs_kappa = std::max(trace.max_abs_kappa, std::abs(c.kappa));
    if (c.state == State::kFinished) {
      trace.finished = true;
      break;
    }
    for (int k = 0; k < substeps; ++k) {
      pose = integrateUnicycle(pose, c.v, c.omega, dt / substeps);
      trace.poses.push_back(pose);
    }
  }
  trace.duration = t;
  return trace;
}

/// Closest-approach distance from the executed trajectory to each waypoint (paper eq. 16).
inline std::vector<double> closestApproach(const Trace& trace, const Mission& mission) {
  std::vector<double> e(mission.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < mission.size(); ++i) {
    for (const Pose2D& p : trace.poses) {
      e[i] = std::min(e[i], std::hypot(p.x - mission[i].pose.x, p.y - mission[i].pose.y));
    }
  }
  return e;
}

}  // namespace orchard_nav::controller::testing
