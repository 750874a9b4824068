// libFuzzer target: every wire -> core conversion of the track_controller node
// (src/components/track_controller_conversions.hpp) on messages built from the input
// (message_archive.hpp): /odom, /waypoints + /waypoint_speeds, /local_plan. Besides "no crash,
// no UB" (ASan + UBSan) it checks each function's contract: only std::invalid_argument may
// leave it, and what it returns is finite, non-negative where a speed, and within the limit.
#include <cmath>
#include <stdexcept>

#include "message_archive.hpp"
#include "track_controller_conversions.hpp"

namespace {

using namespace orchard_nav;
using namespace orchard_nav::reliability::fuzz;
namespace conv = orchard_nav::components::track_controller_conversions;

bool finitePose(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

void checkMission(const controller::Mission& mission, std::size_t max) {
  check(mission.size() >= 1 && mission.size() <= max, "mission size outside [1, max]");
  for (const auto& w : mission.waypoints()) {
    check(finitePose(w.pose), "non-finite waypoint");
    check(std::isfinite(w.speed) && w.speed >= 0.0, "bad waypoint speed");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  MessageReader in(bytes, size);
  const std::size_t max = 1 + in.count(0, kMaxPoses);
  const auto odom = read<nav_msgs::msg::Odometry>(in);
  const auto poses = read<geometry_msgs::msg::PoseArray>(in);
  const auto speeds = read<std_msgs::msg::Float32MultiArray>(in);
  const auto path = read<nav_msgs::msg::Path>(in);

  try {
    check(finitePose(conv::poseFromOdometry(odom)), "non-finite odometry pose");
  } catch (const std::invalid_argument&) {
  }
  try {
    const auto p = conv::posesFromPoseArray(poses, max);
    check(p.size() == poses.poses().size() && !p.empty() && p.size() <= max, "pose count");
    for (const auto& pose : p) check(finitePose(pose), "non-finite pose");
  } catch (const std::invalid_argument&) {
  }
  try {
    const auto v = conv::speedsFromArray(speeds, max);
    check(v.size() == speeds.data().size() && !v.empty() && v.size() <= max, "speed count");
    for (double s : v) check(std::isfinite(s) && s >= 0.0, "bad speed");
  } catch (const std::invalid_argument&) {
  }
  try {
    checkMission(conv::missionFromWaypoints(poses, speeds, max), max);
    check(poses.poses().size() == speeds.data().size(), "mission from lists of different lengths");
  } catch (const std::invalid_argument&) {
  }
  try {
    checkMission(conv::missionFromPath(path, max), max);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
