// Live tuning in a closed loop over DDS: the whole stack drives the straight task (the fault
// tests' harness, stack_harness.hpp), then `ros2 param set`-style requests lower the speed limit
// of the track controller and then of the planner while the robot drives. The controller caps
// every /cmd_vel from its next control cycle on; the planner's next plan (the first stamped
// after the reply) is planned at the new limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "nav_msgs/msg/PathPubSubTypes.h"
#include "ros2_param_client.hpp"
#include "stack_harness.hpp"

namespace orchard_nav::test {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
namespace msg = rcl_interfaces::msg;
namespace srv = rcl_interfaces::srv;

constexpr double kSlow = 0.3;  // m/s, the new limit (the shipped files drive at 0.6)

msg::Parameter doubleParameter(const std::string& name, double value) {
  msg::Parameter p;
  p.name(name);
  p.value().type(3);  // PARAMETER_DOUBLE
  p.value().double_value(value);
  return p;
}

double toSeconds(const builtin_interfaces::msg::Time& t) { return t.sec() + 1e-9 * t.nanosec(); }

double systemNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// A plan starts at the robot's speed and reaches its own within (0.6 - 0.3) / a_max = 0.3 s
/// (a_max = 1 m/s^2); its speed is taken from this far into its planned time on.
constexpr double kSettle = 1.0;  // s

/// One /local_plan as the test saw it: its cycle stamp and its fastest segment (ds / dt) from
/// kSettle on.
struct PlanSpeed {
  double stamp = 0.0;
  double cruise_speed = 0.0;
};

/// Reads /local_plan on the test's own participant (reliable, volatile: matches the planner's
/// reliable keep-last-1 writer).
class LocalPlanReader {
 public:
  explicit LocalPlanReader(RawParticipant& p)
      : reader_(p.reader(
            p.topic("rt/local_plan", dds::TypeSupport(new nav_msgs::msg::PathPubSubType())))) {}

  /// Takes every plan received so far into plans().
  const std::vector<PlanSpeed>& poll() {
    nav_msgs::msg::Path path;
    dds::SampleInfo info;
    while (reader_->take_next_sample(&path, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || path.poses().size() < 2) continue;
      PlanSpeed plan{toSeconds(path.header().stamp()), 0.0};
      const auto& poses = path.poses();
      const double start = toSeconds(poses.front().header().stamp());
      for (std::size_t i = 1; i < poses.size(); ++i) {
        const double t0 = toSeconds(poses[i - 1].header().stamp());
        const double dt = toSeconds(poses[i].header().stamp()) - t0;
        const double ds =
            std::hypot(poses[i].pose().position().x() - poses[i - 1].pose().position().x(),
                       poses[i].pose().position().y() - poses[i - 1].pose().position().y());
        if (t0 - start >= kSettle && dt > 1e-6)
          plan.cruise_speed = std::max(plan.cruise_speed, ds / dt);
      }
      plans_.push_back(plan);
    }
    return plans_;
  }

 private:
  dds::DataReader* reader_;
  std::vector<PlanSpeed> plans_;
};

TEST(LiveTuning, ASpeedLimitSetWhileDrivingHoldsFromTheNextCycle) {
  Stack stack;
  RawParticipant participant(stack.domain());
  LocalPlanReader plans(participant);
  Ros2ParamClient controller(participant, "/track_controller");
  Ros2ParamClient planner(participant, "/planner");
  stack.startAll();
  stack.publishTask();
  ASSERT_TRUE(stack.waitForDriving(seconds(60))) << stack.logs();
  ASSERT_TRUE(controller.waitForServices(seconds(30)));
  ASSERT_TRUE(planner.waitForServices(seconds(30)));
  // Driving at the shipped nominal speed first, so the limit below is a change.
  ASSERT_TRUE(stack.spinUntil([&] { return stack.truthMovingFaster(0.45); }, seconds(20)))
      << stack.logs();
  const auto fast_plans = plans.poll();
  ASSERT_FALSE(fast_plans.empty());
  EXPECT_GT(fast_plans.back().cruise_speed, 0.45);

  // The controller: v_nom and max_speed together (v_nom <= max_speed), atomically.
  srv::SetParametersAtomically_Request slower;
  slower.parameters({doubleParameter("v_nom", kSlow), doubleParameter("max_speed", kSlow)});
  const auto controller_reply = controller.set_atomically.call(slower, milliseconds(5000));
  const auto controller_replied = Clock::now();
  ASSERT_TRUE(controller_reply.has_value());
  ASSERT_TRUE(controller_reply->result().successful()) << controller_reply->result().reason();

  // The planner: nominal_speed and max_speed together (nominal_speed <= max_speed).
  slower.parameters({doubleParameter("nominal_speed", kSlow), doubleParameter("max_speed", kSlow)});
  const auto planner_reply = planner.set_atomically.call(slower, milliseconds(5000));
  const double planner_replied = systemNow();
  ASSERT_TRUE(planner_reply.has_value());
  ASSERT_TRUE(planner_reply->result().successful()) << planner_reply->result().reason();

  // Three plans cycled after the reply (10 Hz), and the robot slowed down.
  const auto after = [&](const std::vector<PlanSpeed>& all) {
    std::vector<PlanSpeed> later;
    for (const auto& p : all) {
      if (p.stamp > planner_replied) later.push_back(p);
    }
    return later;
  };
  ASSERT_TRUE(stack.spinUntil([&] { return after(plans.poll()).size() >= 3; }, seconds(20)))
      << stack.logs();
  ASSERT_TRUE(stack.spinUntil([&] { return !stack.truthMovingFaster(kSlow + 0.03); }, seconds(20)))
      << "the robot still drives at " << stack.truth()->speed << " m/s" << stack.logs();

  const auto commandsAfterTheChange = [&] {
    std::size_t n = 0;
    for (const auto& twist : stack.twists())
      n += twist.at >= controller_replied + milliseconds(100);
    return n;
  };
  ASSERT_TRUE(stack.spinUntil([&] { return commandsAfterTheChange() >= 10; }, seconds(20)))
      << stack.logs();
  // Every /cmd_vel of a control cycle after the change (one control period, 0.1 s, of grace for
  // a command written before the reply and received after it) is within the new cap.
  std::size_t checked = 0;
  for (const auto& twist : stack.twists()) {
    if (twist.at < controller_replied + milliseconds(100)) continue;
    EXPECT_LE(twist.v, kSlow + 1e-9)
        << secondsBetween(controller_replied, twist.at) << " s after the reply";
    ++checked;
  }
  EXPECT_GE(checked, 10u);
  // Every plan of a cycle that began after the reply, the first one included, is planned at the
  // new limit once it has left the robot's current speed behind (a soft limit through J_k:
  // measured up to 10 % above it, 15 % allowed; the plans before the change cruise at 0.65-0.68
  // m/s).
  const auto slow_plans = after(plans.poll());
  std::cout << "cruise speed of the last plan before the change " << fast_plans.back().cruise_speed
            << " m/s, of the first plan after it " << slow_plans.front().cruise_speed
            << " m/s (stamped " << slow_plans.front().stamp - planner_replied
            << " s after the reply); /cmd_vel checked after the controller's reply: " << checked
            << "\n";
  for (const auto& plan : slow_plans) {
    EXPECT_LE(plan.cruise_speed, kSlow * 1.15)
        << "plan stamped " << plan.stamp - planner_replied << " s after the reply";
  }
}

}  // namespace
}  // namespace orchard_nav::test
