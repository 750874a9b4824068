// The perception component over DDS in one process: the component on its own Context, spun on
// a background thread, and a tester node on a second Context (two participants on a per-run test
// domain). The tester plays the localisation (/odom) and the LiDAR driver (/ouster/points, an
// organised Ouster-layout cloud ray-cast by test/perception/synthetic_clouds.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "child_process.hpp"
#include "message_conversions.hpp"
#include "orchard_nav/components/perception_component.hpp"
#include "synthetic_clouds.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;
namespace synthetic = perception::synthetic;

/// The robot in odom: (5, -2), yaw +90 deg, on flat ground z = 0. base_link (bx, by, bz) is at
/// odom (5 - by, -2 + bx, bz).
const Eigen::Isometry3d kOdomFromBase =
    Eigen::Translation3d(5.0, -2.0, 0.0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
/// The LiDAR mount of params/perception.yaml (the simulator's): (0.3, 0, 0.9) m, level.
const Eigen::Isometry3d kBaseFromSensor(Eigen::Translation3d(0.3, 0.0, 0.9));
/// A box 4 m ahead of the robot, base_link x [4, 4.6], y [-0.3, 0.3], z [0, 0.8]; in odom
/// x [5 - 0.3, 5 + 0.3] = [4.7, 5.3], y [-2 + 4, -2 + 4.6] = [2.0, 2.6], z [0, 0.8].
constexpr double kBoxMinX = 4.7, kBoxMaxX = 5.3, kBoxMinY = 2.0, kBoxMaxY = 2.6, kBoxMaxZ = 0.8;

/// A 32 x 512 Ouster-layout scan (48-byte points, NaN holes above the horizon) of the ground
/// plane and the box, in frame os_sensor, stamped `stamp_ns`.
sensor_msgs::msg::PointCloud2 boxScan(std::int64_t stamp_ns) {
  synthetic::Scene scene;
  scene.boxes.push_back(
      {Eigen::Vector3d(kBoxMinX, kBoxMinY, 0.0), Eigen::Vector3d(kBoxMaxX, kBoxMaxY, kBoxMaxZ)});
  synthetic::ScanConfig config;
  config.rows = 32;
  config.cols = 512;
  const auto points = synthetic::castScan(scene, kOdomFromBase * kBaseFromSensor, config);
  PointCloudData cloud = synthetic::packOuster(points, 32, 512);
  cloud.frame_id = "os_sensor";
  cloud.stamp_sec = static_cast<std::int32_t>(stamp_ns / 1'000'000'000);
  cloud.stamp_nanosec = static_cast<std::uint32_t>(stamp_ns % 1'000'000'000);
  return components::msg_conv::toPointCloud2(std::move(cloud));
}

nav_msgs::msg::Odometry odometryAt(std::int64_t stamp_ns) {
  nav_msgs::msg::Odometry m;
  m.header().frame_id("odom");
  m.child_frame_id("base_link");
  m.header().stamp().sec(static_cast<std::int32_t>(stamp_ns / 1'000'000'000));
  m.header().stamp().nanosec(static_cast<std::uint32_t>(stamp_ns % 1'000'000'000));
  m.pose().pose().position().x(5.0);
  m.pose().pose().position().y(-2.0);
  m.pose().pose().orientation().z(std::sin(M_PI / 4));
  m.pose().pose().orientation().w(std::cos(M_PI / 4));
  return m;
}

std::int64_t stampOf(const sensor_msgs::msg::PointCloud2& m) {
  return static_cast<std::int64_t>(m.header().stamp().sec()) * 1'000'000'000 +
         m.header().stamp().nanosec();
}

/// The x, y, z of an /obstacle_points message, read with the layout checked by hand.
std::vector<Eigen::Vector3f> xyzOf(const sensor_msgs::msg::PointCloud2& m) {
  EXPECT_EQ(m.point_step(), 12u);
  EXPECT_EQ(m.data().size(), 12u * m.width() * m.height());
  std::vector<Eigen::Vector3f> out(m.data().size() / 12);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::memcpy(out[i].data(), m.data().data() + 12 * i, 12);
  }
  return out;
}

class Tester {
 public:
  explicit Tester(int domain)
      : context_(ros::ContextOptions{domain, false}),
        node_(context_, ros::NodeOptions{"perception_tester", "/", {}}) {
    node_.finishParameters();
    odom_pub_ = node_.createPublisher<nav_msgs::msg::Odometry>("/odom", ros::Qos::defaults());
    cloud_pub_ = node_.createPublisher<sensor_msgs::msg::PointCloud2>("/ouster/points",
                                                                      ros::Qos::sensorData());
    obstacles_sub_ = node_.createSubscription<sensor_msgs::msg::PointCloud2>(
        "/obstacle_points", ros::Qos::defaults(1),
        [this](const std::shared_ptr<const sensor_msgs::msg::PointCloud2>& m) {
          obstacles.push_back(*m);
        });
  }

  bool waitFor(const std::function<bool()>& done, milliseconds timeout) {
    return context_.executor().spinUntil(done, timeout);
  }
  bool waitForNode(milliseconds timeout) {
    return waitFor(
        [this] {
          return odom_pub_->matchedSubscriptions() > 0 && cloud_pub_->matchedSubscriptions() > 0 &&
                 obstacles_sub_->matchedPublishers() > 0;
        },
        timeout);
  }
  void spinFor(milliseconds duration) {
    waitFor([] { return false; }, duration);
  }
  /// Odometry at stamps t - 0.1 s, t - 0.05 s and t, the robot standing still.
  void sendOdometryUpTo(std::int64_t t) {
    for (std::int64_t dt : {100'000'000, 50'000'000, 0}) odom_pub_->publish(odometryAt(t - dt));
  }
  void sendCloud(const sensor_msgs::msg::PointCloud2& cloud) { cloud_pub_->publish(cloud); }
  /// Latched on /tf_static, as robot_state_publisher (reliable, transient local, depth 1).
  void publishStatic(const tf2_msgs::msg::TFMessage& message) {
    tf_static_pub_ =
        node_.createPublisher<tf2_msgs::msg::TFMessage>("/tf_static", ros::Qos::latched());
    tf_static_pub_->publish(message);
  }

  std::vector<sensor_msgs::msg::PointCloud2> obstacles;

 private:
  ros::Context context_;
  ros::Node node_;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Odometry>> odom_pub_;
  std::shared_ptr<ros::Publisher<sensor_msgs::msg::PointCloud2>> cloud_pub_;
  std::shared_ptr<ros::Subscription<sensor_msgs::msg::PointCloud2>> obstacles_sub_;
  std::shared_ptr<ros::Publisher<tf2_msgs::msg::TFMessage>> tf_static_pub_;
};

ros::RosArgs rosArgs(const std::vector<std::string>& extra) {
  std::vector<std::string> args{"--ros-args"};
  args.insert(args.end(), extra.begin(), extra.end());
  return ros::parseRosArgs(args);
}

class PerceptionNodeTest : public ::testing::Test {
 protected:
  void start(int offset, const std::vector<std::string>& extra_args = {}) {
    const int domain = test::testDomainId(offset);
    node_context_ = std::make_unique<ros::Context>(ros::ContextOptions{domain, false});
    std::vector<std::string> args{"--params-file", PERCEPTION_PARAMS_FILE};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    component_ = std::make_unique<components::PerceptionComponent>(
        *node_context_, ros::NodeOptions{"perception", "/", rosArgs(args)});
    spinner_ = std::thread([this] { node_context_->executor().spin(); });
    tester_ = std::make_unique<Tester>(domain);
    ASSERT_TRUE(tester_->waitForNode(std::chrono::seconds(10)))
        << "the perception node's endpoints did not match the tester's";
  }
  /// Odometry, then the cloud, every 200 ms with a new stamp after `*stamp` until an
  /// /obstacle_points arrives (a best-effort cloud can overtake the reliable odometry, and then
  /// it is dropped). Leaves in `*stamp` the stamp of the last cloud sent.
  bool sendUntilPublished(std::set<std::int64_t>* stamps, std::int64_t* stamp) {
    for (int attempt = 0; attempt < 20 && tester_->obstacles.empty(); ++attempt) {
      *stamp += 200'000'000;
      tester_->sendOdometryUpTo(*stamp);
      tester_->spinFor(milliseconds(50));
      tester_->sendCloud(boxScan(*stamp));
      stamps->insert(*stamp);
      tester_->waitFor([this] { return !tester_->obstacles.empty(); }, milliseconds(150));
    }
    return !tester_->obstacles.empty();
  }
  /// Stops the node's executor so that the component may be inspected from this thread.
  void stopNode() {
    if (node_context_) node_context_->executor().shutdown();
    if (spinner_.joinable()) spinner_.join();
  }
  void TearDown() override {
    stopNode();
    tester_.reset();
    component_.reset();
    node_context_.reset();
  }

  std::unique_ptr<ros::Context> node_context_;
  std::unique_ptr<components::PerceptionComponent> component_;
  std::thread spinner_;
  std::unique_ptr<Tester> tester_;
};

TEST_F(PerceptionNodeTest, PublishesTheBoxInOdomAndNothingOfTheGround) {
  start(61);
  std::set<std::int64_t> stamps;
  std::int64_t stamp = 100'000'000'000;  // 100 s
  ASSERT_TRUE(sendUntilPublished(&stamps, &stamp)) << "no /obstacle_points arrived";
  const auto& out = tester_->obstacles.front();
  EXPECT_EQ(out.header().frame_id(), "odom");
  EXPECT_EQ(stamps.count(stampOf(out)), 1u) << "not stamped with a cloud's stamp";
  ASSERT_EQ(out.fields().size(), 3u);
  EXPECT_EQ(out.fields()[2].name(), "z");
  EXPECT_EQ(out.fields()[2].offset(), 8u);
  EXPECT_EQ(out.fields()[2].datatype(), 7);

  const auto points = xyzOf(out);
  ASSERT_GE(points.size(), 10u);
  // Every point is on the box (voxel centroids: within a voxel of its faces) and above the
  // ground band (obstacle_height 0.15 m); none is on the ground around it.
  constexpr double kMargin = 0.1;
  float nearest_face = 1e9F;
  for (const auto& p : points) {
    EXPECT_GE(p.x(), kBoxMinX - kMargin) << p.transpose();
    EXPECT_LE(p.x(), kBoxMaxX + kMargin) << p.transpose();
    EXPECT_GE(p.y(), kBoxMinY - kMargin) << p.transpose();
    EXPECT_LE(p.y(), kBoxMaxY + kMargin) << p.transpose();
    EXPECT_GT(p.z(), 0.1) << p.transpose();
    EXPECT_LE(p.z(), kBoxMaxZ + kMargin) << p.transpose();
    nearest_face = std::min(nearest_face, p.y());
  }
  // The face the robot sees is the box's y = 2.0 face (base_link x = 4).
  EXPECT_NEAR(nearest_face, kBoxMinY, 0.05);

  stopNode();
  const auto& counts = component_->counts();
  EXPECT_GE(counts.clouds_published, 1u);
  EXPECT_EQ(counts.clouds_received,
            counts.clouds_published + counts.clouds_without_pose + counts.rejectedTotal());
  EXPECT_EQ(counts.rejectedTotal(), 0u);
  EXPECT_EQ(counts.odometry_rejected, 0u);
}

TEST_F(PerceptionNodeTest, WithMountingFromTfStaticCloudsWaitForItThenUseIt) {
  start(66, {"-p", "mounting_from_tf_static:=true"});
  std::int64_t stamp = 100'000'000'000;
  tester_->sendOdometryUpTo(stamp);
  tester_->spinFor(milliseconds(50));
  tester_->sendCloud(boxScan(stamp));
  tester_->spinFor(milliseconds(500));
  EXPECT_TRUE(tester_->obstacles.empty()) << "a cloud was used before the mounting was known";

  // robot_state_publisher's view of the LiDAR: 5 cm higher than params/perception.yaml says
  // (0.9 m), so the mounting in use shows where it came from.
  geometry_msgs::msg::TransformStamped t;
  t.header().frame_id("base_link");
  t.child_frame_id("os_sensor");
  t.transform().translation().x(0.3);
  t.transform().translation().z(0.95);
  t.transform().rotation().w(1.0);
  tf2_msgs::msg::TFMessage tf;
  tf.transforms().push_back(t);
  tester_->publishStatic(tf);
  std::set<std::int64_t> stamps;
  ASSERT_TRUE(sendUntilPublished(&stamps, &stamp)) << "no /obstacle_points after /tf_static";
  stopNode();
  EXPECT_DOUBLE_EQ(component_->pipelineParameters().mounting.z, 0.95);
  EXPECT_DOUBLE_EQ(component_->pipelineParameters().mounting.x, 0.3);
  EXPECT_GE(component_->counts().clouds_rejected.at("no_mounting"), 1u);
}

TEST_F(PerceptionNodeTest, ACloudWithoutOdometryIsDroppedAndCounted) {
  start(62);
  for (int i = 0; i < 3; ++i) {
    tester_->sendCloud(boxScan(100'000'000'000 + i * 100'000'000));
    tester_->spinFor(milliseconds(100));
  }
  tester_->spinFor(milliseconds(700));
  EXPECT_TRUE(tester_->obstacles.empty());
  stopNode();
  const auto& counts = component_->counts();
  EXPECT_GE(counts.clouds_received, 1u);
  EXPECT_EQ(counts.clouds_without_pose, counts.clouds_received);
  EXPECT_EQ(counts.clouds_published, 0u);
}

TEST_F(PerceptionNodeTest, AMalformedCloudIsRejectedAndTheNextGoodOneIsPublished) {
  start(63);
  // A first good cloud, so that the node holds a pose at `stamp` for sure: the bad clouds,
  // stamped alike, then reach the decoder (the pose lookup comes first) and nothing else.
  std::set<std::int64_t> stamps;
  std::int64_t stamp = 100'000'000'000;  // 100 s
  ASSERT_TRUE(sendUntilPublished(&stamps, &stamp)) << "no /obstacle_points arrived";
  tester_->spinFor(milliseconds(300));  // the answer to a retry still on its way, if any
  tester_->obstacles.clear();
  auto bad = boxScan(stamp);
  bad.row_step(bad.row_step() + 4);  // != width * point_step
  for (int i = 0; i < 3; ++i) {
    tester_->sendCloud(bad);
    tester_->spinFor(milliseconds(50));
  }
  tester_->spinFor(milliseconds(200));
  EXPECT_TRUE(tester_->obstacles.empty()) << "a malformed cloud was published";
  ASSERT_TRUE(sendUntilPublished(&stamps, &stamp))
      << "the node published nothing after the bad cloud";
  EXPECT_FALSE(xyzOf(tester_->obstacles.front()).empty());

  stopNode();
  const auto& counts = component_->counts();
  ASSERT_EQ(counts.clouds_rejected.size(), 1u);
  EXPECT_EQ(counts.clouds_rejected.begin()->first, "row_step_mismatch");
  EXPECT_GE(counts.clouds_rejected.begin()->second, 1u);
  EXPECT_GE(counts.clouds_published, 2u);
}

TEST(PerceptionParameterFile, HoldsEveryParameterAndTheSimulatorMount) {
  // Every key of params/perception.yaml is declared (else the constructor throws); the file's
  // values are the core defaults except the sensor frame and mount, set to the simulator's.
  ros::Context context(ros::ContextOptions{test::testDomainId(64), false});
  components::PerceptionComponent with_file(
      context,
      ros::NodeOptions{"perception", "/", rosArgs({"--params-file", PERCEPTION_PARAMS_FILE})});
  components::PerceptionComponent without_file(
      context, ros::NodeOptions{"perception_defaults", "/", rosArgs({})});
  const auto& a = with_file.node().parameters().declared();
  const auto& b = without_file.node().parameters().declared();
  ASSERT_EQ(a.size(), b.size());
  const std::set<std::string> set_for_sim{"sensor_frame", "mounting.x", "mounting.z"};
  const YAML::Node file = YAML::LoadFile(PERCEPTION_PARAMS_FILE)["perception"]["ros__parameters"];
  std::size_t in_file = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& name = a[i].first.name;
    if (name == "use_sim_time" || name == "start_type_description_service")
      continue;  // the layer's
    ++in_file;
    YAML::Node value = YAML::Clone(file);
    std::string rest = name;
    for (std::size_t dot; (dot = rest.find('.')) != std::string::npos;) {
      value.reset(value[rest.substr(0, dot)]);  // (operator= would assign into the tree)
      rest = rest.substr(dot + 1);
    }
    EXPECT_TRUE(value[rest].IsDefined()) << name << " missing from the file";
    if (set_for_sim.count(name) == 0) {
      EXPECT_EQ(ros::toYaml(a[i].second), ros::toYaml(b[i].second)) << name;
    }
  }
  // 31 perception::Parameters + 2 PoseBuffer::Parameters + status_period and
  // mounting_from_tf_static
  EXPECT_EQ(in_file, 35u);
  const auto& p = with_file.pipelineParameters();
  EXPECT_EQ(p.sensor_frame, "os_sensor");  // params/sim.yaml / sim::LidarParameters frame_id
  EXPECT_DOUBLE_EQ(p.mounting.x, 0.3);     // sim mount_x
  EXPECT_DOUBLE_EQ(p.mounting.y, 0.0);
  EXPECT_DOUBLE_EQ(p.mounting.z, 0.9);  // sim mount_z
}

TEST(PerceptionParameters, OutOfRangeValuesNameTheParameter) {
  ros::Context context(ros::ContextOptions{test::testDomainId(65), false});
  const auto message = [&context](const std::vector<std::string>& args) -> std::string {
    try {
      components::PerceptionComponent c(context,
                                        ros::NodeOptions{"perception", "/", rosArgs(args)});
    } catch (const ros::ParameterError& e) {
      return e.what();
    }
    return "accepted";
  };
  // Outside the declared range.
  EXPECT_NE(message({"-p", "voxel_size:=0.01"}).find("voxel_size"), std::string::npos);
  // Inside the declared ranges, refused by the core's validate(): predecimation_size must not
  // exceed voxel_size (0.1), a crop box needs min < max, the buffer history must be > 0.
  EXPECT_NE(message({"-p", "predecimation_size:=0.5"}).find("parameter 'predecimation_size'"),
            std::string::npos);
  EXPECT_NE(message({"-p", "crop.min_x:=30.0"}).find("parameter 'crop.min_x'"), std::string::npos);
  EXPECT_NE(message({"-p", "pose_buffer.history_s:=0.0"}).find("parameter 'pose_buffer.history_s'"),
            std::string::npos);
  EXPECT_NE(message({"-p", "status_period:=0.0"}).find("status_period"), std::string::npos);
  EXPECT_NE(message({"-p", "no_such_parameter:=1"}).find("no_such_parameter"), std::string::npos);
}

}  // namespace
}  // namespace orchard_nav
