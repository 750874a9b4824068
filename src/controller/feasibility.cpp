#include "orchard_nav/controller/feasibility.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "orchard_nav/controller/control_law.hpp"

namespace orchard_nav::controller {

std::string toString(FeasibilityReason reason) {
  switch (reason) {
    case FeasibilityReason::kBehind:
      return "behind";
    case FeasibilityReason::kTurnTooTight:
      return "turn_too_tight";
    case FeasibilityReason::kSpeedAboveLimit:
      return "speed_above_limit";
  }
  return "unknown";
}

FeasibilityReport checkFeasibility(const Mission& mission, std::size_t first_index,
                                   const Pose2D& robot, double min_turning_radius,
                                   double reach_radius, double max_speed) {
  if (!(min_turning_radius > 0.0) || !(reach_radius > 0.0) || !(max_speed > 0.0)) {
    throw std::invalid_argument(
        "checkFeasibility: min_turning_radius, reach_radius and max_speed must be > 0");
  }
  if (!isFinite(robot)) throw std::invalid_argument("checkFeasibility: non-finite robot pose");

  FeasibilityReport report;
  Pose2D approach = robot;
  for (std::size_t i = first_index; i < mission.size(); ++i) {
    const Waypoint& w = mission[i];
    const bool already_reached =
        i == first_index && distanceTo(robot, w.pose.x, w.pose.y) < reach_radius;
    if (!already_reached) {
      const RobotFramePoint p = toRobotFrame(approach, w.pose.x, w.pose.y);
      const double radius = requiredTurningRadius(p);
      auto add = [&](FeasibilityReason reason, const std::string& text) {
        std::ostringstream msg;
        msg << "waypoint " << i << " (" << w.pose.x << ", " << w.pose.y << "): " << text;
        report.issues.push_back({i, reason, p.dx, p.dy, radius, msg.str()});
      };
      if (p.dx < 0.0) {
        std::ostringstream text;
        text << "behind the approach pose (dx = " << p.dx << " m); reaching it needs a loop";
        add(FeasibilityReason::kBehind, text.str());
      }
      if (radius < min_turning_radius) {
        std::ostringstream text;
        text << "needs turning radius " << radius << " m < R_min " << min_turning_radius << " m";
        add(FeasibilityReason::kTurnTooTight, text.str());
      }
      // The arrival heading at W_i is approximated by the direction from the approach point.
      approach = {w.pose.x, w.pose.y, std::atan2(w.pose.y - approach.y, w.pose.x - approach.x)};
    } else {
      approach = {w.pose.x, w.pose.y, robot.theta};
    }
    if (w.speed > max_speed) {
      std::ostringstream msg;
      msg << "waypoint " << i << ": speed " << w.speed << " m/s above max_speed " << max_speed
          << " m/s; commanded at max_speed";
      report.issues.push_back({i, FeasibilityReason::kSpeedAboveLimit, 0.0, 0.0, 0.0, msg.str()});
    }
  }
  return report;
}

}  // namespace orchard_nav::controller
