// The planner component over DDS in one process: the component on its own Context, spun on a
// background thread, and a tester node on a second Context (two participants on a per-run test
// domain, so every message crosses the wire as between two processes). The tester plays
// localisation (/odom), perception (/obstacle_points) and the mission source (/plan).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "child_process.hpp"
#include "orchard_nav/components/planner_component.hpp"
#include "planner_test_messages.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;

/// d_safe of the default footprint: sqrt(0.5^2 + 0.375^2) + 0.10 = 0.625 + 0.10 [m].
constexpr double kSafeDistance = 0.725;
/// Odometry speed of the tester's robot [m/s]; with a_max = 1 m/s^2 a stop takes
/// v0 / a = 0.5 s over v0^2 / (2 a) = 0.125 m.
constexpr double kRobotSpeed = 0.5;

/// Points on the surface of a box x in [3.0, 3.4], y in [-0.2, 0.2], z in {0.2, 0.6}, every
/// 0.05 m: an obstacle on the straight task path.
std::vector<std::vector<float>> boxPoints() {
  std::vector<std::vector<float>> out;
  for (int i = 0; i <= 8; ++i) {
    for (int j = 0; j <= 8; ++j) {
      for (float z : {0.2f, 0.6f}) out.push_back({3.0f + 0.05f * i, -0.2f + 0.05f * j, z});
    }
  }
  return out;
}

double stampSeconds(const geometry_msgs::msg::PoseStamped& p) {
  return p.header().stamp().sec() + 1e-9 * p.header().stamp().nanosec();
}

double pathLength(const nav_msgs::msg::Path& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.poses().size(); ++i) {
    const auto& a = path.poses()[i - 1].pose().position();
    const auto& b = path.poses()[i].pose().position();
    length += std::hypot(b.x() - a.x(), b.y() - a.y());
  }
  return length;
}

class Tester {
 public:
  explicit Tester(int domain)
      : context_(ros::ContextOptions{domain, false, 1u << 20}),
        node_(context_, ros::NodeOptions{"planner_tester", "/", {}}) {
    node_.finishParameters();
    odom_pub_ = node_.createPublisher<nav_msgs::msg::Odometry>("/odom", ros::Qos::defaults());
    cloud_pub_ = node_.createPublisher<sensor_msgs::msg::PointCloud2>("/obstacle_points",
                                                                      ros::Qos::defaults(1));
    plan_pub_ = node_.createPublisher<nav_msgs::msg::Path>("/plan", ros::Qos::latched());
    waypoints_pub_ =
        node_.createPublisher<geometry_msgs::msg::PoseArray>("/waypoints", ros::Qos::latched());
    speeds_pub_ = node_.createPublisher<std_msgs::msg::Float32MultiArray>("/waypoint_speeds",
                                                                          ros::Qos::latched());
    local_plan_sub_ = node_.createSubscription<nav_msgs::msg::Path>(
        "/local_plan", ros::Qos::defaults(1),
        [this](const std::shared_ptr<const nav_msgs::msg::Path>& m) { local_plans.push_back(*m); });
    guide_sub_ = node_.createSubscription<nav_msgs::msg::Path>(
        "/guide_path", ros::Qos::defaults(1),
        [this](const std::shared_ptr<const nav_msgs::msg::Path>& m) { guide_paths.push_back(*m); });
    cloud = test::makeXyzCloud(boxPoints());
    odom_timer_ = node_.createTimer(milliseconds(50), [this] {
      odom_pub_->publish(test::odometry(0.0, 0.0, 0.0, kRobotSpeed));
    });
    cloud_timer_ = node_.createTimer(milliseconds(100), [this] {
      if (publish_cloud) cloud_pub_->publish(cloud);
    });
  }

  bool waitFor(const std::function<bool()>& done, milliseconds timeout) {
    return context_.executor().spinUntil(done, timeout);
  }
  bool waitForPlanner(milliseconds timeout) {
    return waitFor(
        [this] {
          return odom_pub_->matchedSubscriptions() > 0 && cloud_pub_->matchedSubscriptions() > 0 &&
                 plan_pub_->matchedSubscriptions() > 0 &&
                 local_plan_sub_->matchedPublishers() > 0 && guide_sub_->matchedPublishers() > 0;
        },
        timeout);
  }
  void sendTaskPath() { plan_pub_->publish(test::straightPath(0.0, 20.0, 0.5)); }
  /// Waypoints along +y (x = 0, y = 1 ... 10) at 0.5 m/s.
  void sendWaypointsAlongY() {
    geometry_msgs::msg::PoseArray poses;
    poses.header().frame_id("odom");
    for (int i = 1; i <= 10; ++i) poses.poses().push_back(test::planarPose(0.0, i, M_PI / 2));
    std_msgs::msg::Float32MultiArray speeds;
    speeds.data(std::vector<float>(10, 0.5f));
    waypoints_pub_->publish(poses);
    speeds_pub_->publish(speeds);
  }

  bool publish_cloud = false;
  sensor_msgs::msg::PointCloud2 cloud;
  std::vector<nav_msgs::msg::Path> local_plans;
  std::vector<nav_msgs::msg::Path> guide_paths;

 private:
  ros::Context context_;
  ros::Node node_;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Odometry>> odom_pub_;
  std::shared_ptr<ros::Publisher<sensor_msgs::msg::PointCloud2>> cloud_pub_;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Path>> plan_pub_;
  std::shared_ptr<ros::Publisher<geometry_msgs::msg::PoseArray>> waypoints_pub_;
  std::shared_ptr<ros::Publisher<std_msgs::msg::Float32MultiArray>> speeds_pub_;
  std::shared_ptr<ros::Subscription<nav_msgs::msg::Path>> local_plan_sub_, guide_sub_;
  std::unique_ptr<ros::Timer> odom_timer_, cloud_timer_;
};

ros::RosArgs rosArgs(const std::vector<std::string>& extra) {
  std::vector<std::string> args{"--ros-args"};
  args.insert(args.end(), extra.begin(), extra.end());
  return ros::parseRosArgs(args);
}

class PlannerNodeTest : public ::testing::Test {
 protected:
  void start(int offset, const std::vector<std::string>& ros_args = {}) {
    const int domain = test::testDomainId(offset);
    planner_context_ = std::make_unique<ros::Context>(ros::ContextOptions{domain, false, 1u << 20});
    component_ = std::make_unique<components::PlannerComponent>(
        *planner_context_, ros::NodeOptions{"planner", "/", rosArgs(ros_args)});
    spinner_ = std::thread([this] { planner_context_->executor().spin(); });
    tester_ = std::make_unique<Tester>(domain);
    ASSERT_TRUE(tester_->waitForPlanner(std::chrono::seconds(10)))
        << "the planner's endpoints did not match the tester's";
  }
  /// Stops the planner's executor, so that the component may be inspected from this thread.
  void stopPlanner() {
    if (planner_context_) planner_context_->executor().shutdown();
    if (spinner_.joinable()) spinner_.join();
  }
  void TearDown() override {
    stopPlanner();
    tester_.reset();
    component_.reset();
    planner_context_.reset();
  }

  std::unique_ptr<ros::Context> planner_context_;
  std::unique_ptr<components::PlannerComponent> component_;
  std::thread spinner_;
  std::unique_ptr<Tester> tester_;
};

TEST_F(PlannerNodeTest, AvoidsABoxOnThePathAndStopsWhenTheCloudGoesStale) {
  start(41);
  tester_->publish_cloud = true;
  tester_->sendTaskPath();

  // A plan past the box (x > 3.4 + d_safe) is a planned avoidance, not a stop.
  const auto passes_box = [](const nav_msgs::msg::Path& p) {
    return !p.poses().empty() && p.poses().back().pose().position().x() > 3.4 + kSafeDistance;
  };
  ASSERT_TRUE(tester_->waitFor(
      [&] { return !tester_->local_plans.empty() && passes_box(tester_->local_plans.back()); },
      std::chrono::seconds(8)))
      << "no avoiding plan arrived";
  tester_->local_plans.clear();
  ASSERT_TRUE(
      tester_->waitFor([&] { return tester_->local_plans.size() >= 5; }, std::chrono::seconds(3)));
  const auto box = boxPoints();
  for (const auto& plan : tester_->local_plans) {
    ASSERT_TRUE(passes_box(plan));
    EXPECT_EQ(plan.header().frame_id(), "odom");
    ASSERT_GE(plan.poses().size(), 2u);
    for (std::size_t i = 1; i < plan.poses().size(); ++i) {
      EXPECT_GT(stampSeconds(plan.poses()[i]), stampSeconds(plan.poses()[i - 1])) << i;
    }
    for (const auto& pose : plan.poses()) {
      const double x = pose.pose().position().x();
      const double y = pose.pose().position().y();
      double nearest = 1e9;
      for (const auto& q : box) nearest = std::min(nearest, std::hypot(x - q[0], y - q[1]));
      // The planner checks the continuous curve in steps of check_min_step = 0.01 m.
      EXPECT_GE(nearest, kSafeDistance - 0.01) << "pose (" << x << ", " << y << ")";
    }
  }
  ASSERT_FALSE(tester_->guide_paths.empty());
  EXPECT_GE(tester_->guide_paths.back().poses().size(), 2u);

  // No more clouds: once the last one is older than cloud_timeout (0.25 s), a plan that holds
  // the robot where it is (planner_component.hpp, Safety).
  tester_->publish_cloud = false;
  const auto stale_since = std::chrono::steady_clock::now();
  tester_->local_plans.clear();
  const auto is_stop = [](const nav_msgs::msg::Path& p) { return pathLength(p) < 0.5; };
  ASSERT_TRUE(tester_->waitFor(
      [&] { return !tester_->local_plans.empty() && is_stop(tester_->local_plans.back()); },
      std::chrono::seconds(4)))
      << "a stale cloud did not stop the robot";
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stale_since).count();
  // The last cloud reached the planner after stale_since - 0.1 s at the earliest.
  EXPECT_GE(waited, 0.25 - 0.1);
  const nav_msgs::msg::Path stop = tester_->local_plans.back();
  // One pose, at the robot (odometry at the origin, heading +x), at zero speed.
  ASSERT_EQ(stop.poses().size(), 1u);
  EXPECT_NEAR(stop.poses()[0].pose().position().x(), 0.0, 1e-9);
  EXPECT_NEAR(stop.poses()[0].pose().position().y(), 0.0, 1e-9);
}

TEST_F(PlannerNodeTest, MalformedCloudsAreRejectedAndNeverCountAsFresh) {
  start(42);
  auto bad = test::makeXyzCloud(boxPoints());
  bad.row_step(bad.row_step() - 1);  // would make the decoder read past a row
  tester_->cloud = bad;
  tester_->publish_cloud = true;
  tester_->sendTaskPath();
  // Only malformed clouds: every plan is the holding plan, never a planned one.
  ASSERT_TRUE(
      tester_->waitFor([&] { return tester_->local_plans.size() >= 10; }, std::chrono::seconds(8)));
  for (const auto& plan : tester_->local_plans) EXPECT_LT(pathLength(plan), 0.5);
  stopPlanner();
  EXPECT_GE(component_->rejectedCount("obstacle_points"), 5u);
  EXPECT_EQ(component_->rejectedCount("plan"), 0u);
}

TEST_F(PlannerNodeTest, WaypointsAfterThePlanBecomeTheTaskPath) {
  start(43);
  tester_->cloud = test::makeXyzCloud({});  // a valid empty cloud: nothing in view
  tester_->publish_cloud = true;
  tester_->sendTaskPath();
  const auto ends_beyond = [this](double x, double y) {
    if (tester_->local_plans.empty() || tester_->local_plans.back().poses().empty()) return false;
    const auto& end = tester_->local_plans.back().poses().back().pose().position();
    return end.x() > x && end.y() > y;
  };
  ASSERT_TRUE(tester_->waitFor([&] { return ends_beyond(3.0, -0.1); }, std::chrono::seconds(8)))
      << "no plan along /plan (+x) in an empty scene";
  tester_->sendWaypointsAlongY();
  ASSERT_TRUE(tester_->waitFor([&] { return ends_beyond(-0.5, 3.0); }, std::chrono::seconds(5)))
      << "the /waypoints that arrived after /plan were not planned along (+y)";
}

TEST(PlannerParameterFile, HoldsEveryParameterWithItsDefault) {
  // Every key of params/planner.yaml is declared (else the constructor throws), and every
  // declared value read from the file equals the value declared without it: the file holds the
  // defaults. use_sim_time is the layer's own and not in the file.
  ros::Context context(ros::ContextOptions{test::testDomainId(44), false, 1u << 20});
  components::PlannerComponent with_file(
      context, ros::NodeOptions{"planner", "/", rosArgs({"--params-file", PLANNER_PARAMS_FILE})});
  components::PlannerComponent without_file(context,
                                            ros::NodeOptions{"planner_defaults", "/", rosArgs({})});
  const auto& a = with_file.node().parameters().declared();
  const auto& b = without_file.node().parameters().declared();
  ASSERT_EQ(a.size(), b.size());
  const YAML::Node file = YAML::LoadFile(PLANNER_PARAMS_FILE)["planner"]["ros__parameters"];
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& name = a[i].first.name;
    EXPECT_EQ(ros::toYaml(a[i].second), ros::toYaml(b[i].second)) << name;
    if (name != "use_sim_time" && name != "start_type_description_service") {
      EXPECT_TRUE(file[name].IsDefined()) << name << " missing";
    }
  }
  EXPECT_EQ(file.size() + 2, a.size());  // + the layer's own two
}

}  // namespace
}  // namespace orchard_nav
