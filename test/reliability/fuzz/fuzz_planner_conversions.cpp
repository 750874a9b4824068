// libFuzzer target: every wire -> core conversion of the planner node
// (src/components/planner_conversions.hpp) on messages built from the input
// (message_archive.hpp): /odom, /plan, /waypoints + /waypoint_speeds, /obstacle_points. Checks,
// besides ASan + UBSan: only std::invalid_argument leaves a function; returned points and
// speeds are finite (speeds >= 0) and within the limit; a decoded cloud accounts for every
// point (kept + non-finite = width x height).
#include <cmath>
#include <stdexcept>

#include "message_archive.hpp"
#include "planner_conversions.hpp"

namespace {

using namespace orchard_nav;
using namespace orchard_nav::reliability::fuzz;
namespace conv = orchard_nav::components::planner_conversions;

void checkTaskPath(const conv::TaskPath& path, std::size_t max) {
  check(!path.points.empty() && path.points.size() <= max, "task path size outside [1, max]");
  check(path.speeds.empty() || path.speeds.size() == path.points.size(), "speeds per point");
  for (const auto& p : path.points) check(p.allFinite(), "non-finite task point");
  for (double s : path.speeds) check(std::isfinite(s) && s >= 0.0, "bad task speed");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  MessageReader in(bytes, size);
  const std::size_t max = 1 + in.count(0, kMaxPoses);
  const std::size_t max_points = 1 + in.count(0, 1U << 20);
  const auto odom = read<nav_msgs::msg::Odometry>(in);
  const auto path = read<nav_msgs::msg::Path>(in);
  const auto poses = read<geometry_msgs::msg::PoseArray>(in);
  const auto speeds = read<std_msgs::msg::Float32MultiArray>(in);
  const auto cloud = read<sensor_msgs::msg::PointCloud2>(in);

  try {
    const auto state = conv::robotStateFromOdometry(odom);
    check(std::isfinite(state.pose.x) && std::isfinite(state.pose.y) &&
              std::isfinite(state.pose.theta) && std::isfinite(state.speed),
          "non-finite robot state");
  } catch (const std::invalid_argument&) {
  }
  try {
    const auto task = conv::taskPathFromPath(path, max);
    checkTaskPath(task, max);
    check(task.speeds.empty(), "speeds from a Path");
  } catch (const std::invalid_argument&) {
  }
  try {
    const auto task = conv::taskPathFromWaypoints(poses, speeds, max);
    checkTaskPath(task, max);
    check(task.speeds.size() == task.points.size(), "a speed per waypoint");
  } catch (const std::invalid_argument&) {
  }
  try {
    const auto decoded = conv::decodeObstacleCloud(cloud, max_points);
    const std::uint64_t total = static_cast<std::uint64_t>(cloud.width()) * cloud.height();
    check(total <= max_points, "cloud beyond max_points accepted");
    check(decoded.points.size() + decoded.non_finite == total, "points + non_finite != w*h");
    for (const auto& p : decoded.points) check(p.allFinite(), "non-finite obstacle point");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
