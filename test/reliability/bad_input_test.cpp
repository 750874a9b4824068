// Bad input from a foreign publisher (issue 8): a Cyclone DDS C program (bad_publisher.c)
// writes malformed PointCloud2, Path, Odometry and PoseArray + speeds messages in ROS 2 layout
// to perception, planner and track_controller running as separate processes. Each case must be
// rejected with a counted, rate-limited warning in the log of every node it reaches; every node
// keeps running; no /cmd_vel moves the robot and the planner accepts no task. A valid mission
// from the same program at the end shows that the controller could have moved the robot.
//
// The planner's /local_plan is remapped to /planner/local_plan and the controller's to
// /controller/local_plan, so that the foreign program alone feeds the controller's plan input
// and the test sees whatever the planner makes of the bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <regex>

#include "child_process.hpp"
#include "domain_lease.hpp"
#include "orchard_nav/ros/node.hpp"
#include "stack_harness.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using test::readFile;

constexpr int kSamplesPerCase = 20;  // at 20 Hz: 1 s of bad input per case

/// Where a case must show up: a log line of `node` containing `marker`.
struct Expectation {
  std::string node, marker;
};
struct Case {
  std::string name;
  std::vector<Expectation> expected;
};

/// The "(N ... so far)" counts of the lines of `text` that contain `marker`.
std::vector<long> countsOfLines(const std::string& text, const std::string& marker) {
  static const std::regex count_re(R"(\((\d+) [a-z ]*so far\))");
  std::vector<long> counts;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    std::smatch m;
    if (line.find(marker) != std::string::npos && std::regex_search(line, m, count_re)) {
      counts.push_back(std::stol(m[1]));
    }
    begin = end + 1;
  }
  return counts;
}

class BadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto log = [this](const std::string& n) { return logPath(n); };
    const std::string params = PARAMS_DIR;
    children_["perception"] = std::make_unique<test::ChildProcess>(
        std::vector<std::string>{PERCEPTION_PATH, "--ros-args", "--params-file",
                                 params + "/perception.yaml"},
        std::vector<std::string>{lease_.env()}, log("perception"));
    children_["planner"] = std::make_unique<test::ChildProcess>(
        std::vector<std::string>{PLANNER_PATH, "--ros-args", "--params-file",
                                 params + "/planner.yaml", "-r", "local_plan:=/planner/local_plan"},
        std::vector<std::string>{lease_.env()}, log("planner"));
    children_["track_controller"] = std::make_unique<test::ChildProcess>(
        std::vector<std::string>{TRACK_CONTROLLER_PATH, "--ros-args", "--params-file",
                                 params + "/track_controller.yaml", "-r",
                                 "local_plan:=/controller/local_plan"},
        std::vector<std::string>{lease_.env()}, log("track_controller"));

    context_ = std::make_unique<ros::Context>(ros::ContextOptions{lease_.id(), false, 8u << 20});
    node_ = std::make_unique<ros::Node>(*context_, ros::NodeOptions{"bad_input_test", "/", {}});
    node_->finishParameters();
    odom_pub_ = node_->createPublisher<nav_msgs::msg::Odometry>("/odom", ros::Qos::defaults(10));
    cmd_sub_ = node_->createSubscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", ros::Qos::defaults(10),
        [this](const std::shared_ptr<const geometry_msgs::msg::Twist>& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++commands_;
          max_speed_ = std::max(max_speed_, std::abs(m->linear().x()));
          max_turn_ = std::max(max_turn_, std::abs(m->angular().z()));
        });
    plan_sub_ = node_->createSubscription<nav_msgs::msg::Path>(
        "/planner/local_plan", ros::Qos::defaults(1),
        [this](const std::shared_ptr<const nav_msgs::msg::Path>&) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++planner_plans_;
        });
    // The robot at rest at the origin, stamped with the system clock as the nodes' clocks.
    odom_timer_ = node_->createTimer(milliseconds(50), [this] {
      nav_msgs::msg::Odometry odom;
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::system_clock::now().time_since_epoch())
                          .count();
      odom.header().stamp().sec(static_cast<std::int32_t>(ns / 1000000000));
      odom.header().stamp().nanosec(static_cast<std::uint32_t>(ns % 1000000000));
      odom.header().frame_id("odom");
      odom.child_frame_id("base_link");
      odom.pose().pose().orientation().w(1.0);
      odom_pub_->publish(odom);
    });
    ASSERT_TRUE(spinUntil(
        [this] { return odom_pub_->matchedSubscriptions() >= 3 && commands() > 0; }, seconds(30)))
        << "the nodes did not come up" << logs();
    spinFor(milliseconds(1000));  // perception's pose buffer fills, every node has odometry
  }

  void TearDown() override {
    odom_timer_.reset();
    plan_sub_.reset();
    cmd_sub_.reset();
    odom_pub_.reset();
    node_.reset();
    context_.reset();
    for (const char* name : {"track_controller", "planner", "perception"}) children_.erase(name);
  }

  std::string logPath(const std::string& name) const {
    return ::testing::TempDir() + "bad_input_" + std::to_string(lease_.id()) + "_" + name + ".log";
  }
  std::string logs() const {
    std::string all;
    for (const char* name : {"perception", "planner", "track_controller", "publisher"}) {
      all += "\n--- " + std::string(name) + " log:\n" + readFile(logPath(name));
    }
    return all;
  }
  bool spinUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    return context_->executor().spinUntil(done, timeout);
  }
  void spinFor(std::chrono::milliseconds d) {
    spinUntil([] { return false; }, d);
  }
  int commands() {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_;
  }

  /// Runs the foreign publisher for one case while this process keeps spinning (odometry).
  void publish(const std::string& which, int count) {
    test::ChildProcess publisher({BAD_PUBLISHER_PATH, which, std::to_string(count)}, {lease_.env()},
                                 logPath("publisher"));
    int status = -1;
    spinUntil(
        [&] {
          status = publisher.wait(milliseconds(0));
          return status >= 0;
        },
        seconds(40));
    ASSERT_EQ(status, 0) << which << logs();
    spinFor(milliseconds(300));  // the last samples reach the callbacks and the logs
  }

  test::DomainLease lease_;
  std::map<std::string, std::unique_ptr<test::ChildProcess>> children_;
  std::unique_ptr<ros::Context> context_;
  std::unique_ptr<ros::Node> node_;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Odometry>> odom_pub_;
  std::shared_ptr<ros::Subscription<geometry_msgs::msg::Twist>> cmd_sub_;
  std::shared_ptr<ros::Subscription<nav_msgs::msg::Path>> plan_sub_;
  std::unique_ptr<ros::Timer> odom_timer_;
  std::mutex mutex_;
  int commands_ = 0;
  int planner_plans_ = 0;
  double max_speed_ = 0.0, max_turn_ = 0.0;
};

TEST_F(BadInputTest, EveryMalformedMessageIsRejectedCountedAndNeverMovesTheRobot) {
  const std::string cloud_in = "rejected a cloud on /ouster/points: ";
  const std::string obstacles = "ignoring /obstacle_points: ";
  const std::vector<Case> cases = {
      {"cloud_lying_sizes", {{"perception", cloud_in}, {"planner", obstacles}}},
      {"cloud_unknown_datatype", {{"perception", cloud_in}, {"planner", obstacles}}},
      {"cloud_too_many_points", {{"perception", cloud_in}, {"planner", obstacles}}},
      {"cloud_nan_inf", {{"perception", cloud_in}, {"planner", obstacles}}},
      {"path_nan",
       {{"planner", "ignoring /plan: "},
        {"track_controller", "ignoring /controller/local_plan: "}}},
      {"path_empty",
       {{"planner", "ignoring /plan: "},
        {"track_controller", "ignoring /controller/local_plan: "}}},
      {"path_huge",
       {{"planner", "ignoring /plan: "},
        {"track_controller", "ignoring /controller/local_plan: "}}},
      {"odom_nan",
       {{"perception", "ignoring /odom: "},
        {"planner", "ignoring /odom: "},
        {"track_controller", "ignoring /odom: "}}},
      {"odom_bad_quaternion",
       {{"perception", "ignoring /odom: "},
        {"planner", "ignoring /odom: "},
        {"track_controller", "ignoring /odom: "}}},
      {"waypoints_length_mismatch",
       {{"planner", "mismatches so far"}, {"track_controller", "mismatches so far"}}},
      {"waypoints_negative_speed",
       {{"planner", "is negative"}, {"track_controller", "is negative"}}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::map<std::string, std::size_t> before;
    for (const auto& e : c.expected) before[e.node] = readFile(logPath(e.node)).size();
    const auto started = test::Clock::now();
    publish(c.name, kSamplesPerCase);
    // At most one warning per second and key: the lines a case may print.
    const auto allowed = static_cast<std::size_t>(
        1.0 + std::ceil(test::secondsBetween(started, test::Clock::now())));
    for (const auto& e : c.expected) {
      const std::string added = readFile(logPath(e.node)).substr(before[e.node]);
      const auto counts = countsOfLines(added, e.marker);
      ASSERT_FALSE(counts.empty())
          << e.node << " did not warn with a count ('" << e.marker << "'); its new output:\n"
          << added;
      // Rate-limited: one line per second at most, fewer than the samples.
      EXPECT_LE(counts.size(), allowed) << e.node << " is not rate-limited:\n" << added;
      EXPECT_LT(counts.size(), static_cast<std::size_t>(kSamplesPerCase));
      const std::string first = added.substr(added.find(e.marker));
      std::printf("%-26s %-16s %zu warning line(s), counts %ld..%ld: %s\n", c.name.c_str(),
                  e.node.c_str(), counts.size(), counts.front(), counts.back(),
                  first.substr(0, std::min<std::size_t>(first.find('\n'), 110)).c_str());
    }
    for (const auto& [name, child] : children_) {
      ASSERT_TRUE(child->running()) << name << " died on " << c.name << logs();
    }
    spinFor(milliseconds(1100));  // the next case's first warning is past the 1 s throttle
  }

  // Counted, not only printed: a few more bad odometry samples after the throttle period (more
  // than one, as the best-effort, keep-last-1 /odom reader may let the test's own odometry
  // replace one) report every rejection so far: 2 x 20 from the two odometry cases, fewer only
  // if best effort dropped some, but more than the 20 of one case.
  const auto before = readFile(logPath("track_controller")).size();
  publish("odom_nan", 5);
  const auto counts =
      countsOfLines(readFile(logPath("track_controller")).substr(before), "ignoring /odom: ");
  ASSERT_FALSE(counts.empty()) << "no warning for the last bad odometry" << logs();
  EXPECT_GT(counts.front(), kSamplesPerCase) << "the count does not include throttled warnings";

  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_EQ(max_speed_, 0.0) << "a bad message moved the robot" << logs();
    EXPECT_EQ(max_turn_, 0.0) << "a bad message turned the robot" << logs();
    EXPECT_EQ(planner_plans_, 0) << "the planner accepted a bad task" << logs();
    EXPECT_GT(commands_, 100) << "the controller stopped publishing /cmd_vel";
  }

  // Control: a valid mission from the same foreign program moves the robot, so the zeros above
  // were the nodes' doing, not a blind test.
  publish("waypoints_valid", 3);
  EXPECT_TRUE(spinUntil(
      [this] {
        std::lock_guard<std::mutex> lock(mutex_);
        return max_speed_ > 0.0;
      },
      seconds(5)))
      << "a valid mission from the foreign publisher did not move the robot" << logs();
}

}  // namespace
}  // namespace orchard_nav
