// orchard_nav_test_docker_stack_check: the host side of scripts/docker_check.sh. It joins the
// domain of the containers from outside them (ROS_DOMAIN_ID) and gives the stack one mission:
//
//   /plan       nav_msgs/Path, latched: a straight line from the robot's true position to GOAL
//               (0.5 m spacing, frame odom), for our planner;
//   /waypoints  geometry_msgs/PoseArray, latched, one pose = GOAL, for a swapped-in foreign
//               controller (test/interop/foreign_controller.c). No /waypoint_speeds, so our
//               planner keeps the /plan (it takes /waypoints only as a pair).
//
// It reads /sim/ground_truth (the true pose), /sim/collision, /odom and /cmd_vel, and prints
// one line per event, flushed, for the script:
//   MARK wall_ns=N          once, when the robot has travelled --mark-after metres;
//   ZERO_TWIST wall_ns=N    a zero /cmd_vel after a non-zero one (the robot is told to stop);
//   PROGRESS ... travelled=M   about every 2 s of sim time;
//   RESULT ...              the metrics, last.
// Exit 0 when the robot rests within --tolerance of GOAL (|v| < 0.05 m/s for 1 s of sim time)
// without a collision and, with --box, after going around the box: while the robot's centre is
// alongside it (|x - x_box| <= box length / 2) its lateral offset clears it,
//   min |y - y_box| >= (box width + robot width) / 2,
// which any run without a collision must satisfy (an independent check of /sim/collision on the
// true pose). Exit 1 on a collision, a timeout, a missing topic or a failed pass; 2 on bad usage.
//
//   orchard_nav_test_docker_stack_check --goal X Y [--box X Y LENGTH WIDTH] [--robot-width W]
//       [--timeout SIM_S] [--startup-timeout WALL_S] [--tolerance M] [--mark-after M]
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/signal_watcher.hpp"

namespace {

using namespace orchard_nav;

std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double stampSeconds(const builtin_interfaces::msg::Time& t) {
  return static_cast<double>(t.sec()) + 1e-9 * static_cast<double>(t.nanosec());
}

geometry_msgs::msg::Pose poseAt(double x, double y, double yaw) {
  geometry_msgs::msg::Pose pose;
  pose.position().x(x);
  pose.position().y(y);
  pose.orientation().z(std::sin(yaw / 2));
  pose.orientation().w(std::cos(yaw / 2));
  return pose;
}

struct Options {
  std::vector<double> goal, box;
  double robot_width = 0.75;
  double timeout = 120.0, startup_timeout = 90.0, tolerance = 0.3, mark_after = -1.0;
};

struct TruthSample {
  double t, x, y, v;
};

bool isZero(const geometry_msgs::msg::Twist& t) {
  return t.linear().x() == 0.0 && t.linear().y() == 0.0 && t.linear().z() == 0.0 &&
         t.angular().x() == 0.0 && t.angular().y() == 0.0 && t.angular().z() == 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"drives the docker stack to a goal and checks the run on /sim/ground_truth"};
  app.add_option("--goal", o.goal, "goal X Y in odom [m]")->required()->expected(2);
  app.add_option("--box", o.box, "obstacle X Y LENGTH WIDTH to pass [m]")->expected(4);
  app.add_option("--robot-width", o.robot_width, "robot width [m]")->check(CLI::PositiveNumber);
  app.add_option("--timeout", o.timeout, "sim seconds from the mission to the goal")
      ->check(CLI::PositiveNumber);
  app.add_option("--startup-timeout", o.startup_timeout, "wall seconds to the first true pose")
      ->check(CLI::PositiveNumber);
  app.add_option("--tolerance", o.tolerance, "goal distance [m]")->check(CLI::PositiveNumber);
  app.add_option("--mark-after", o.mark_after, "print MARK after this distance travelled [m]");
  CLI11_PARSE(app, argc, argv);

  // Before any thread exists (signal_watcher.hpp); the executor is known once the node is.
  std::atomic<ros::Executor*> executor{nullptr};
  ros::SignalWatcher signals([&executor](int) {
    if (ros::Executor* e = executor.load()) e->shutdown();
  });
  ros::Context context(ros::ContextOptions{});
  ros::Node node(context, ros::NodeOptions{"orchard_nav_docker_stack_check", "/", {}});
  node.finishParameters();
  executor = &node.executor();

  std::vector<TruthSample> truth;
  bool collided = false;
  std::size_t odom_count = 0, cmd_count = 0, zero_after_motion = 0;
  bool last_cmd_zero = true;
  auto truth_sub = node.createSubscription<nav_msgs::msg::Odometry>(
      "/sim/ground_truth", ros::Qos::sensorData(),
      [&](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) {
        const double t = stampSeconds(m->header().stamp());
        if (!truth.empty() && t <= truth.back().t) return;
        truth.push_back({t, m->pose().pose().position().x(), m->pose().pose().position().y(),
                         m->twist().twist().linear().x()});
      });
  auto collision_sub = node.createSubscription<geometry_msgs::msg::PoseStamped>(
      "/sim/collision", ros::Qos::latched(), [&](const auto& m) {
        if (!collided) {
          std::printf("COLLISION at x=%.2f y=%.2f\n", m->pose().position().x(),
                      m->pose().position().y());
          std::fflush(stdout);
        }
        collided = true;
      });
  auto odom_sub = node.createSubscription<nav_msgs::msg::Odometry>(
      "/odom", ros::Qos::sensorData(), [&](const auto&) { ++odom_count; });
  auto cmd_sub = node.createSubscription<geometry_msgs::msg::Twist>(
      "/cmd_vel", ros::Qos::sensorData(10),
      [&](const std::shared_ptr<const geometry_msgs::msg::Twist>& m) {
        ++cmd_count;
        const bool zero = isZero(*m);
        if (zero && !last_cmd_zero) {
          ++zero_after_motion;
          std::printf("ZERO_TWIST wall_ns=%lld\n", static_cast<long long>(wallNs()));
          std::fflush(stdout);
        }
        last_cmd_zero = zero;
      });

  const auto stopped = [&] { return signals.received() != 0; };
  if (!node.executor().spinUntil(
          [&] { return !truth.empty() || stopped(); },
          std::chrono::milliseconds(static_cast<long long>(o.startup_timeout * 1000)))) {
    std::printf(
        "FAIL: no /sim/ground_truth within %.0f s (is the sim container up, on this "
        "ROS_DOMAIN_ID?)\n",
        o.startup_timeout);
    return 1;
  }
  if (stopped()) return 1;

  // The mission, from where the robot is now.
  const TruthSample start = truth.back();
  const double gx = o.goal[0], gy = o.goal[1];
  const double length = std::hypot(gx - start.x, gy - start.y);
  const double heading = std::atan2(gy - start.y, gx - start.x);
  nav_msgs::msg::Path plan;
  plan.header().frame_id("odom");
  const int n = std::max(1, static_cast<int>(std::ceil(length / 0.5)));
  for (int i = 0; i <= n; ++i) {
    geometry_msgs::msg::PoseStamped p;
    p.header().frame_id("odom");
    const double s = static_cast<double>(i) / n;
    p.pose(poseAt(start.x + s * (gx - start.x), start.y + s * (gy - start.y), heading));
    plan.poses().push_back(p);
  }
  geometry_msgs::msg::PoseArray waypoints;
  waypoints.header().frame_id("odom");
  waypoints.poses().push_back(poseAt(gx, gy, heading));
  auto plan_pub = node.createPublisher<nav_msgs::msg::Path>("/plan", ros::Qos::latched());
  auto waypoints_pub =
      node.createPublisher<geometry_msgs::msg::PoseArray>("/waypoints", ros::Qos::latched());
  plan_pub->publish(plan);
  waypoints_pub->publish(waypoints);
  std::printf("MISSION from x=%.2f y=%.2f to x=%.2f y=%.2f (%.1f m)\n", start.x, start.y, gx, gy,
              length);
  std::fflush(stdout);

  // Follow the run on the true pose.
  double travelled = 0.0, last_progress = start.t, still_since = -1.0;
  std::size_t seen = truth.size();
  bool marked = false, reached = false;
  const auto done = [&] {
    if (stopped() || collided) return true;
    for (; seen < truth.size(); ++seen) {
      travelled += std::hypot(truth[seen].x - truth[seen - 1].x, truth[seen].y - truth[seen - 1].y);
    }
    const TruthSample& now = truth.back();
    if (!marked && o.mark_after >= 0.0 && travelled >= o.mark_after) {
      marked = true;
      std::printf("MARK wall_ns=%lld travelled=%.2f\n", static_cast<long long>(wallNs()),
                  travelled);
      std::fflush(stdout);
    }
    const double to_goal = std::hypot(gx - now.x, gy - now.y);
    if (now.t - last_progress >= 2.0) {
      last_progress = now.t;
      std::printf("PROGRESS t=%.1f x=%.2f y=%.2f v=%.2f to_goal=%.2f travelled=%.2f\n",
                  now.t - start.t, now.x, now.y, now.v, to_goal, travelled);
      std::fflush(stdout);
    }
    if (to_goal < o.tolerance && std::abs(now.v) < 0.05) {
      if (still_since < 0.0) still_since = now.t;
      if (now.t - still_since >= 1.0) reached = true;
    } else {
      still_since = -1.0;
    }
    return reached || now.t - start.t > o.timeout;
  };
  // Wall limit: the sim runs at real time or faster when the CPU allows; a loaded machine may
  // run it slower, so allow three wall seconds per sim second.
  node.executor().spinUntil(
      done, std::chrono::milliseconds(static_cast<long long>(o.timeout * 3000 + 10000)));

  // Metrics over the run (from the mission on).
  const TruthSample& end = truth.back();
  double max_lateral = 0.0, pass_offset = 1e9;
  bool beside_box = false;
  const double ux = std::cos(heading), uy = std::sin(heading);
  for (const auto& s : truth) {
    if (s.t < start.t) continue;
    max_lateral = std::max(max_lateral, std::abs(-(s.x - start.x) * uy + (s.y - start.y) * ux));
    if (o.box.size() == 4 && std::abs(s.x - o.box[0]) <= 0.5 * o.box[2]) {
      beside_box = true;
      pass_offset = std::min(pass_offset, std::abs(s.y - o.box[1]));
    }
  }
  std::printf(
      "RESULT sim_s=%.1f travelled_m=%.2f end_x=%.2f end_y=%.2f to_goal_m=%.2f "
      "max_lateral_m=%.2f odom_msgs=%zu cmd_vel_msgs=%zu zero_twists=%zu collision=%d\n",
      end.t - start.t, travelled, end.x, end.y, std::hypot(gx - end.x, gy - end.y), max_lateral,
      odom_count, cmd_count, zero_after_motion, collided ? 1 : 0);
  if (o.box.size() == 4 && beside_box) {
    std::printf("RESULT box_pass_offset_m=%.2f (clears at %.3f)\n", pass_offset,
                0.5 * (o.box[3] + o.robot_width));
  }

  int failures = 0;
  const auto fail = [&](const char* what) {
    std::printf("FAIL: %s\n", what);
    ++failures;
  };
  if (stopped()) fail("interrupted");
  if (collided) fail("the robot collided (/sim/collision)");
  if (!reached) fail("the robot did not come to rest at the goal in time");
  if (odom_count == 0) fail("no /odom received");
  if (cmd_count == 0) fail("no /cmd_vel received");
  if (o.box.size() == 4) {
    const double clear = 0.5 * (o.box[3] + o.robot_width);
    if (!beside_box) fail("the robot never came beside the box");
    if (pass_offset < clear) fail("the robot did not pass the box at a clearing offset");
  }
  std::fflush(stdout);
  return failures == 0 ? 0 : 1;
}
