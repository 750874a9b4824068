#include "orchard_nav/controller/mission.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace orchard_nav::controller {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("mission: " + what); }

std::string at(std::size_t i) { return " at waypoint " + std::to_string(i); }

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(b.x - a.x, b.y - a.y); }

}  // namespace

Mission::Mission(std::vector<Waypoint> waypoints) : waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) fail("no waypoints (a mission needs at least one)");
  if (waypoints_.size() > kMaxWaypoints) {
    fail(std::to_string(waypoints_.size()) + " waypoints, more than the limit of " +
         std::to_string(kMaxWaypoints));
  }
  for (std::size_t i = 0; i < waypoints_.size(); ++i) {
    const Waypoint& w = waypoints_[i];
    if (!isFinite(w.pose)) fail("non-finite pose" + at(i));
    if (!std::isfinite(w.speed)) fail("non-finite speed" + at(i));
    if (w.speed < 0.0) {
      std::ostringstream msg;
      msg << "negative speed " << w.speed << at(i) << " (expected >= 0; 0 means pause)";
      fail(msg.str());
    }
    if (i > 0 && distance(waypoints_[i - 1].pose, w.pose) < kDuplicateTolerance) {
      fail("waypoint " + std::to_string(i) + " duplicates waypoint " + std::to_string(i - 1) +
           " (consecutive positions closer than 1e-6 m)");
    }
  }
}

Mission Mission::fromPosesAndSpeeds(const std::vector<Pose2D>& poses,
                                    const std::vector<double>& speeds) {
  if (poses.size() != speeds.size()) {
    fail(std::to_string(poses.size()) + " poses but " + std::to_string(speeds.size()) +
         " speeds (expected one speed per pose)");
  }
  std::vector<Waypoint> waypoints;
  waypoints.reserve(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) waypoints.push_back({poses[i], speeds[i]});
  return Mission(std::move(waypoints));
}

double Mission::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    total += distance(waypoints_[i - 1].pose, waypoints_[i].pose);
  }
  return total;
}

Mission resample(const Mission& mission, double spacing, double between_pauses_speed) {
  if (!std::isfinite(spacing) || spacing <= 0.0) {
    fail("resample spacing must be finite and > 0, got " + std::to_string(spacing));
  }
  if (!std::isfinite(between_pauses_speed) || between_pauses_speed <= 0.0) {
    fail("resample between_pauses_speed must be finite and > 0, got " +
         std::to_string(between_pauses_speed));
  }
  std::vector<Waypoint> out;
  out.push_back(mission[0]);
  for (std::size_t i = 0; i + 1 < mission.size(); ++i) {
    const Waypoint& a = mission[i];
    const Waypoint& b = mission[i + 1];
    const double dx = b.pose.x - a.pose.x;
    const double dy = b.pose.y - a.pose.y;
    const double length = std::hypot(dx, dy);
    // n_i = max(ceil(l_i / s) - 1, 0); computed in double first so a huge ratio is caught
    // before it is converted to an integer.
    const double n_real = std::max(std::ceil(length / spacing) - 1.0, 0.0);
    if (static_cast<double>(out.size()) + n_real + 1.0 > static_cast<double>(kMaxWaypoints)) {
      fail("resampling at spacing " + std::to_string(spacing) + " m would exceed " +
           std::to_string(kMaxWaypoints) + " waypoints");
    }
    const auto n = static_cast<std::size_t>(n_real);
    const double heading = std::atan2(dy, dx);
    const bool both_pause = a.speed == 0.0 && b.speed == 0.0;
    for (std::size_t k = 1; k <= n; ++k) {
      const double u = static_cast<double>(k) / static_cast<double>(n + 1);
      Waypoint w;
      w.pose = {a.pose.x + u * dx, a.pose.y + u * dy, heading};
      w.speed = both_pause ? between_pauses_speed : a.speed + u * (b.speed - a.speed);
      out.push_back(w);
    }
    out.push_back(b);
  }
  return Mission(std::move(out));
}

Mission missionFromTimedPath(const std::vector<TimedPose>& path) {
  if (path.empty()) fail("timed path has no poses");
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!isFinite(path[i].pose) || !std::isfinite(path[i].time)) {
      fail("non-finite pose or time" + at(i) + " of the timed path");
    }
    if (i > 0 && !(path[i].time > path[i - 1].time)) {
      std::ostringstream msg;
      msg << "timed path times must increase strictly: t[" << i << "] = " << path[i].time
          << " after t[" << i - 1 << "] = " << path[i - 1].time;
      fail(msg.str());
    }
  }
  std::vector<Waypoint> out;
  out.push_back({path[0].pose, 0.0});
  std::size_t last_kept = 0;  // index in `path` of the pose behind out.back()
  bool starts_standing = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double ds = distance(path[last_kept].pose, path[i].pose);
    if (ds < kDuplicateTolerance) {
      out.back().speed = 0.0;  // the plan stands still here: a planned stop
      if (out.size() == 1) starts_standing = true;
      continue;
    }
    // path[i - 1] is the last pose of any standing-still run, so dt is the time of motion.
    const double speed = ds / (path[i].time - path[i - 1].time);
    if (out.size() == 1 && !starts_standing) out.front().speed = speed;
    out.push_back({path[i].pose, speed});
    last_kept = i;
  }
  return Mission(std::move(out));
}

}  // namespace orchard_nav::controller
