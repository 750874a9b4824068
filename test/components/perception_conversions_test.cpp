// Perception node conversions without DDS: odometry → stamped pose (with its validation) and
// obstacle points → PointCloud2 (PointCloud2 ⇄ PointCloudData and the stamp checks are tested in
// message_conversions_test.cpp). Expected values by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "perception_conversions.hpp"

namespace orchard_nav {
namespace {

namespace conv = components::perception_conversions;

/// Odometry at stamp 12 s + 345 ns, position (1, -2, 0.5), yaw 90 deg:
/// q = (0, 0, sin 45 deg, cos 45 deg).
nav_msgs::msg::Odometry odometry() {
  nav_msgs::msg::Odometry m;
  m.header().frame_id("odom");
  m.child_frame_id("base_link");
  m.header().stamp().sec(12);
  m.header().stamp().nanosec(345);
  m.pose().pose().position().x(1.0);
  m.pose().pose().position().y(-2.0);
  m.pose().pose().position().z(0.5);
  m.pose().pose().orientation().z(std::sqrt(0.5));
  m.pose().pose().orientation().w(std::sqrt(0.5));
  return m;
}

TEST(PerceptionConversions, OdometryGivesThePoseAtItsExactStamp) {
  const perception::StampedPose pose = conv::stampedPoseFromOdometry(odometry());
  EXPECT_EQ(pose.stamp_ns, 12'000'000'345);
  EXPECT_DOUBLE_EQ(pose.position.x(), 1.0);
  EXPECT_DOUBLE_EQ(pose.position.y(), -2.0);
  EXPECT_DOUBLE_EQ(pose.position.z(), 0.5);
  // Yaw 90 deg maps base_link +x onto odom +y.
  const Eigen::Vector3d x_axis = pose.orientation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x_axis.x(), 0.0, 1e-12);
  EXPECT_NEAR(x_axis.y(), 1.0, 1e-12);
}

TEST(PerceptionConversions, OdometryQuaternionSlightlyOffUnitIsNormalised) {
  auto m = odometry();
  m.pose().pose().orientation().w(std::sqrt(0.5) * 1.0005);  // |q| ~ 1.00025
  const auto pose = conv::stampedPoseFromOdometry(m);
  EXPECT_NEAR(pose.orientation.norm(), 1.0, 1e-12);
}

TEST(PerceptionConversions, OdometryWithEmptyFrameIsTakenAsOdom) {
  auto m = odometry();
  m.header().frame_id("");
  EXPECT_NO_THROW(conv::stampedPoseFromOdometry(m));
}

TEST(PerceptionConversions, BadOdometryIsRefusedWithItsReason) {
  const auto refuses = [](const nav_msgs::msg::Odometry& m, const char* words) {
    try {
      conv::stampedPoseFromOdometry(m);
      ADD_FAILURE() << "accepted; expected a refusal mentioning " << words;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  auto m = odometry();
  m.header().frame_id("map");
  refuses(m, "frame_id");
  m = odometry();
  m.pose().pose().position().y(std::numeric_limits<double>::quiet_NaN());
  refuses(m, "position.y");
  m = odometry();
  m.pose().pose().orientation().x(std::numeric_limits<double>::infinity());
  refuses(m, "orientation.x");
  m = odometry();
  m.pose().pose().orientation().w(0.0);  // |q| = sqrt(0.5) = 0.707
  refuses(m, "unit quaternion");
  m = odometry();
  m.pose().pose().orientation().w(std::sqrt(0.5) * 1.003);  // |q| ~ 1.0015 > 1 + 1e-3
  refuses(m, "unit quaternion");
  m = odometry();
  m.header().stamp().nanosec(1'000'000'000u);
  refuses(m, "nanosec");
}

TEST(PerceptionConversions, ObstacleCloudIsXyzFloat32InOdomWithTheCloudStamp) {
  const std::vector<perception::Point3f> points{{1.5F, -2.0F, 0.25F}, {3.0F, 4.0F, 5.0F}};
  // 1,700,000,000.123456789 s
  const auto m = conv::obstacleCloudMessage(points, 1'700'000'000'123'456'789);
  EXPECT_EQ(m.header().frame_id(), "odom");
  EXPECT_EQ(m.header().stamp().sec(), 1'700'000'000);
  EXPECT_EQ(m.header().stamp().nanosec(), 123'456'789u);
  EXPECT_EQ(m.height(), 1u);
  EXPECT_EQ(m.width(), 2u);
  EXPECT_EQ(m.point_step(), 12u);
  EXPECT_EQ(m.row_step(), 24u);
  EXPECT_FALSE(m.is_bigendian());
  ASSERT_EQ(m.fields().size(), 3u);
  const char* names[3] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m.fields()[i].name(), names[i]);
    EXPECT_EQ(m.fields()[i].offset(), 4 * i);
    EXPECT_EQ(m.fields()[i].datatype(), 7);  // FLOAT32
    EXPECT_EQ(m.fields()[i].count(), 1u);
  }
  ASSERT_EQ(m.data().size(), 24u);
  float values[6];
  std::memcpy(values, m.data().data(), sizeof(values));
  const float expected[6] = {1.5F, -2.0F, 0.25F, 3.0F, 4.0F, 5.0F};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(values[i], expected[i]) << i;
}

TEST(PerceptionConversions, NoObstaclesIsAnEmptyCloud) {
  const auto m = conv::obstacleCloudMessage({}, 5);
  EXPECT_EQ(m.width(), 0u);
  EXPECT_EQ(m.row_step(), 0u);
  EXPECT_TRUE(m.data().empty());
  EXPECT_EQ(m.fields().size(), 3u);
}

/// /tf_static with one transform parent → child: translation (x, y, z), quaternion q.
tf2_msgs::msg::TFMessage staticTransform(const std::string& parent, const std::string& child,
                                         double x, double y, double z, double qx, double qy,
                                         double qz, double qw) {
  geometry_msgs::msg::TransformStamped t;
  t.header().frame_id(parent);
  t.child_frame_id(child);
  t.transform().translation().x(x);
  t.transform().translation().y(y);
  t.transform().translation().z(z);
  t.transform().rotation().x(qx);
  t.transform().rotation().y(qy);
  t.transform().rotation().z(qz);
  t.transform().rotation().w(qw);
  tf2_msgs::msg::TFMessage m;
  m.transforms().push_back(t);
  return m;
}

TEST(MountingFromStaticTransforms, TranslationAndYaw) {
  // Yaw 90 deg: q = (0, 0, sin 45 deg, cos 45 deg).
  const auto m =
      conv::mountingFromStaticTransforms(staticTransform("base_link", "os_sensor", 0.3, -0.1, 0.9,
                                                         0, 0, std::sqrt(0.5), std::sqrt(0.5)),
                                         "base_link", "os_sensor");
  ASSERT_TRUE(m.has_value());
  EXPECT_DOUBLE_EQ(m->x, 0.3);
  EXPECT_DOUBLE_EQ(m->y, -0.1);
  EXPECT_DOUBLE_EQ(m->z, 0.9);
  EXPECT_NEAR(m->roll, 0.0, 1e-12);
  EXPECT_NEAR(m->pitch, 0.0, 1e-12);
  EXPECT_NEAR(m->yaw, M_PI / 2, 1e-12);
}

TEST(MountingFromStaticTransforms, PitchAndRoll) {
  // Pitch 0.2 rad (nose down): q = (0, sin 0.1, 0, cos 0.1); roll -0.3: (sin -0.15, 0, 0, cos).
  const auto pitched = conv::mountingFromStaticTransforms(
      staticTransform("base_link", "os_sensor", 0, 0, 1, 0, std::sin(0.1), 0, std::cos(0.1)),
      "base_link", "os_sensor");
  ASSERT_TRUE(pitched.has_value());
  EXPECT_NEAR(pitched->pitch, 0.2, 1e-12);
  EXPECT_NEAR(pitched->roll, 0.0, 1e-12);
  const auto rolled = conv::mountingFromStaticTransforms(
      staticTransform("base_link", "os_sensor", 0, 0, 1, std::sin(-0.15), 0, 0, std::cos(-0.15)),
      "base_link", "os_sensor");
  ASSERT_TRUE(rolled.has_value());
  EXPECT_NEAR(rolled->roll, -0.3, 1e-12);
  EXPECT_NEAR(rolled->yaw, 0.0, 1e-12);
}

TEST(MountingFromStaticTransforms, OtherFramesAreNotTheMounting) {
  EXPECT_FALSE(
      conv::mountingFromStaticTransforms(
          staticTransform("base_link", "imu_link", 0, 0, 0.2, 0, 0, 0, 1), "base_link", "os_sensor")
          .has_value());
  EXPECT_FALSE(
      conv::mountingFromStaticTransforms(
          staticTransform("chassis", "os_sensor", 0, 0, 0.2, 0, 0, 0, 1), "base_link", "os_sensor")
          .has_value());
}

TEST(MountingFromStaticTransforms, ABadTransformIsRefused) {
  EXPECT_THROW(conv::mountingFromStaticTransforms(
                   staticTransform("base_link", "os_sensor", 0, 0, 1, 0, 0, 0, 0.5), "base_link",
                   "os_sensor"),
               std::invalid_argument);  // |q| = 0.5
  EXPECT_THROW(conv::mountingFromStaticTransforms(
                   staticTransform("base_link", "os_sensor", NAN, 0, 1, 0, 0, 0, 1), "base_link",
                   "os_sensor"),
               std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav
