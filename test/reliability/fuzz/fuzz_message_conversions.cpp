// libFuzzer target: the shared wire -> core conversions of src/components/message_conversions
// .hpp (time, frame, pose and quaternion, odometry pose, counts, speeds) and the sim node's
// only wire input, /cmd_vel (sim_conversions::toVelocityCommand), on messages built from the
// input (message_archive.hpp). Checks, besides ASan + UBSan: only std::invalid_argument leaves
// a checked conversion; accepted values are finite (speeds >= 0, |q| within tolerance); time
// round trips stay normalised; a Twist with any non-finite component never becomes a command.
#include <cmath>
#include <stdexcept>

#include "message_archive.hpp"
#include "message_conversions.hpp"
#include "sim_conversions.hpp"

namespace {

using namespace orchard_nav;
using namespace orchard_nav::reliability::fuzz;
namespace msg_conv = orchard_nav::components::msg_conv;

bool allFinite(const geometry_msgs::msg::Twist& t) {
  return std::isfinite(t.linear().x()) && std::isfinite(t.linear().y()) &&
         std::isfinite(t.linear().z()) && std::isfinite(t.angular().x()) &&
         std::isfinite(t.angular().y()) && std::isfinite(t.angular().z());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  MessageReader in(bytes, size);
  builtin_interfaces::msg::Time stamp;
  visit(in, stamp);
  double seconds = 0.0;
  in.f64(seconds);
  std::string frame;
  in.str(frame);
  const auto odom = read<nav_msgs::msg::Odometry>(in);
  const auto speeds = read<std_msgs::msg::Float32MultiArray>(in);
  const auto twist = read<geometry_msgs::msg::Twist>(in);
  const std::size_t max = in.count(0, kMaxPoses);

  try {
    const std::int64_t ns = msg_conv::toNanoseconds(stamp);
    check(stamp.nanosec() < msg_conv::kNanosecondsPerSecond, "unnormalised stamp accepted");
    check(ns == static_cast<std::int64_t>(stamp.sec()) * 1000000000 + stamp.nanosec(), "ns");
    check(std::isfinite(msg_conv::toSeconds(stamp)), "non-finite seconds");
  } catch (const std::invalid_argument&) {
    check(stamp.nanosec() >= msg_conv::kNanosecondsPerSecond, "normalised stamp refused");
  }
  try {
    const auto t = msg_conv::toTimeMessage(seconds);
    check(std::isfinite(seconds) && seconds >= 0.0, "bad time accepted");
    check(t.nanosec() < msg_conv::kNanosecondsPerSecond && t.sec() >= 0, "time not normalised");
  } catch (const std::invalid_argument&) {
  }
  try {
    msg_conv::requireOdomFrame(frame, "fuzz");
    check(frame.empty() || frame == msg_conv::kOdomFrame, "foreign frame accepted");
  } catch (const std::invalid_argument&) {
  }
  try {
    const Pose2D p = msg_conv::toPose2D(odom.pose().pose(), "pose");
    check(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta), "pose");
    const auto& q = odom.pose().pose().orientation();
    const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
    check(std::abs(norm - 1.0) <= msg_conv::kQuaternionNormTolerance, "non-unit q accepted");
  } catch (const std::invalid_argument&) {
  }
  try {
    const Pose2D p = msg_conv::planarPoseFromOdometry(odom);
    check(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta), "odometry pose");
  } catch (const std::invalid_argument&) {
  }
  try {
    msg_conv::requireCount(speeds.data().size(), max, "speeds", "speeds", "max");
    check(!speeds.data().empty() && speeds.data().size() <= max, "count outside [1, max]");
  } catch (const std::invalid_argument&) {
  }
  try {
    const auto v = msg_conv::speedsFromArray(speeds);
    check(v.size() == speeds.data().size(), "speed count changed");
    for (double s : v) check(std::isfinite(s) && s >= 0.0, "bad speed accepted");
  } catch (const std::invalid_argument&) {
  }
  const auto command = components::sim_conversions::toVelocityCommand(twist);
  check(command.has_value() == allFinite(twist), "non-finite Twist became a command");
  if (command) {
    check(command->linear == twist.linear().x() && command->angular == twist.angular().z(),
          "command differs from the Twist");
  }
  return 0;
}
