// The conversions every node shares (src/components/message_conversions.hpp) and the log
// number format (text_format.hpp), without DDS. Expected values are worked out by hand in the
// comments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "conversion_test_support.hpp"
#include "message_conversions.hpp"
#include "text_format.hpp"

namespace orchard_nav::components::msg_conv {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using test::expectRejected;
using test::rejection;

builtin_interfaces::msg::Time stamp(std::int32_t sec, std::uint32_t nanosec) {
  builtin_interfaces::msg::Time t;
  t.sec(sec);
  t.nanosec(nanosec);
  return t;
}

// --- Time --------------------------------------------------------------------------------

TEST(MessageConversionsTime, SplitsIntoSecondsAndRoundedNanoseconds) {
  // 12.3456789015 s → 12 s + 345678901.5 ns, rounded to 345678902 (to the nearest ns; the
  // double holds 12.34567890149999…, so accept either neighbour of the half).
  const auto t = toTimeMessage(12.3456789015);
  EXPECT_EQ(t.sec(), 12);
  EXPECT_NEAR(static_cast<double>(t.nanosec()), 345678901.5, 0.6);
  // 1.9999999999 s is 0.1 ns short of 2 s: rounds up into the next second, nanosec = 0.
  const auto carry = toTimeMessage(1.9999999999);
  EXPECT_EQ(carry.sec(), 2);
  EXPECT_EQ(carry.nanosec(), 0u);
  EXPECT_EQ(toTimeMessage(0.0).sec(), 0);
  EXPECT_EQ(toTimeMessage(0.0).nanosec(), 0u);
  // 12.000000001 s = 12 s + 1 ns.
  const auto one_ns = toTimeMessage(12.000000001);
  EXPECT_EQ(one_ns.sec(), 12);
  EXPECT_EQ(one_ns.nanosec(), 1u);
}

TEST(MessageConversionsTime, RoundTripsThroughSeconds) {
  EXPECT_DOUBLE_EQ(toSeconds(toTimeMessage(3.25)), 3.25);
  EXPECT_DOUBLE_EQ(toSeconds(toTimeMessage(12.000000001)), 12.000000001);
  EXPECT_DOUBLE_EQ(toSeconds(stamp(12, 500000000u)), 12.5);
}

TEST(MessageConversionsTime, RejectsNegativeNonFiniteAndOutOfRangeTimes) {
  EXPECT_THROW(toTimeMessage(-0.001), std::invalid_argument);
  EXPECT_THROW(toTimeMessage(-1.0), std::invalid_argument);
  EXPECT_THROW(toTimeMessage(kNaN), std::invalid_argument);
  EXPECT_THROW(toTimeMessage(kInf), std::invalid_argument);
  EXPECT_THROW(toTimeMessage(3.0e9), std::invalid_argument);  // past 2^31 s
  // The bound is the largest int32, 2^31 - 1 = 2147483647 s: just below it is representable.
  EXPECT_THROW(toTimeMessage(2147483647.0), std::invalid_argument);
  EXPECT_EQ(toTimeMessage(2147483646.5).sec(), 2147483646);
  EXPECT_EQ(toTimeMessage(2147483646.5).nanosec(), 500000000u);
}

TEST(MessageConversionsTime, NanosecondsAreExact) {
  // 1,700,000,000 s + 999,999,999 ns needs 61 bits: exact in int64, not in a double.
  EXPECT_EQ(toNanoseconds(stamp(1'700'000'000, 999'999'999u)), 1'700'000'000'999'999'999);
  EXPECT_EQ(toNanoseconds(stamp(0, 0u)), 0);
}

TEST(MessageConversionsTime, UnnormalisedStampsAreRefused) {
  expectRejected([] { toSeconds(stamp(11, 1'000'000'000u)); }, "stamp nanosec 1000000000");
  expectRejected([] { toNanoseconds(stamp(11, 2'000'000'000u)); }, "is not below 1e9");
}

// --- Frames ------------------------------------------------------------------------------

TEST(MessageConversionsFrame, OdomOrEmptyIsAcceptedAnythingElseRefused) {
  EXPECT_NO_THROW(requireOdomFrame("odom", "path"));
  EXPECT_NO_THROW(requireOdomFrame("", "path"));
  const std::string why = rejection([] { requireOdomFrame("map", "odometry"); });
  EXPECT_EQ(why.rfind("odometry is in frame 'map'", 0), 0u) << why;  // starts with `what`
  EXPECT_NE(why.find("frame_id 'odom'"), std::string::npos) << why;
  expectRejected([] { requireOdomFrame("Odom", "cloud"); }, "frame 'Odom'");  // case matters
}

// --- Poses and quaternions ---------------------------------------------------------------

TEST(MessageConversionsPose, YawQuaternionByHand) {
  // yaw = π/2: q = (0, 0, sin π/4, cos π/4) = (0, 0, √2/2, √2/2).
  const auto q = yawToQuaternion(kPi / 2);
  EXPECT_DOUBLE_EQ(q.x(), 0.0);
  EXPECT_DOUBLE_EQ(q.y(), 0.0);
  EXPECT_NEAR(q.z(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-15);
  // yaw = π: q = (0, 0, 1, 0).
  const auto half_turn = yawToQuaternion(kPi);
  EXPECT_NEAR(half_turn.z(), 1.0, 1e-15);
  EXPECT_NEAR(half_turn.w(), 0.0, 1e-15);
}

TEST(MessageConversionsPose, PlanarPoseSurvivesTheRoundTrip) {
  for (const double yaw : {-3.0, -kPi / 2, -0.2, 0.0, 0.7, kPi / 2, 3.1}) {
    const Pose2D pose2d{1.5, -2.25, yaw};
    const geometry_msgs::msg::Pose msg = toPoseMessage(pose2d);
    EXPECT_DOUBLE_EQ(msg.position().z(), 0.0);
    const Pose2D back = toPose2D(msg);
    EXPECT_DOUBLE_EQ(back.x, 1.5);
    EXPECT_DOUBLE_EQ(back.y, -2.25);
    EXPECT_NEAR(wrapAngle(back.theta - yaw), 0.0, 1e-12) << "yaw " << yaw;
  }
}

TEST(MessageConversionsPose, TakesYawOfAUnitQuaternion) {
  // q = (0, 0, sin 45°, cos 45°) is a 90° turn about z: yaw = pi/2.
  const Pose2D p = toPose2D(test::yawPose(1.5, -2.0, kPi / 2));
  EXPECT_DOUBLE_EQ(p.x, 1.5);
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_NEAR(p.theta, kPi / 2, 1e-12);
}

TEST(MessageConversionsPose, RefusesNonFiniteAndNonUnitQuaternions) {
  auto p = test::yawPose(0, 0, 0);
  p.position().x(kNaN);
  expectRejected([&] { toPose2D(p); }, "position.x is not finite");
  p = test::yawPose(0, 0, 0);
  p.position().z(kInf);  // z is dropped from the planar pose but still checked
  expectRejected([&] { toPose2D(p); }, "position.z is not finite");
  p = test::yawPose(0, 0, 0);
  p.orientation().z(kInf);
  expectRejected([&] { toPose2D(p); }, "orientation.z");
  p = test::yawPose(0, 0, 0);
  p.orientation().w(0.0);  // the all-zero quaternion: |q| = 0
  expectRejected([&] { toPose2D(p); }, "orientation is not a unit quaternion (|q| = 0.000000)");
  p = test::yawPose(0, 0, 0);
  p.orientation().w(1.002);  // |q| = 1.002, off by 2e-3 > 1e-3
  expectRejected([&] { toPose2D(p); }, "unit quaternion");
  p.orientation().w(1.0005);  // off by 5e-4: a float round-trip, accepted
  EXPECT_NO_THROW(toPose2D(p));
  p.orientation().w(0.9985);  // off by 1.5e-3 below 1: refused too
  expectRejected([&] { toPose2D(p); }, "unit quaternion");
}

TEST(MessageConversionsPose, FieldNamesCarryThePrefix) {
  auto p = test::yawPose(0, 0, 0);
  p.position().y(kNaN);
  expectRejected([&] { requireValidPose(p, "pose"); }, "pose.position.y is not finite");
  p = test::yawPose(0, 0, 0);
  p.orientation().w(0.5);  // |q| = 0.5
  expectRejected([&] { requireValidPose(p, "pose"); }, "pose.orientation is not a unit quaternion");
  EXPECT_NO_THROW(requireValidPose(test::yawPose(3, 4, 1), "pose"));
}

TEST(MessageConversionsPose, OdometryPoseIsCheckedForFrameAndValues) {
  nav_msgs::msg::Odometry odom;
  odom.header().frame_id("odom");
  odom.pose().pose(test::yawPose(3.0, 4.0, -kPi / 4));
  const Pose2D p = planarPoseFromOdometry(odom);
  EXPECT_DOUBLE_EQ(p.x, 3.0);
  EXPECT_DOUBLE_EQ(p.y, 4.0);
  EXPECT_NEAR(p.theta, -kPi / 4, 1e-12);
  odom.header().frame_id("");
  EXPECT_NO_THROW(planarPoseFromOdometry(odom));
  odom.header().frame_id("map");
  expectRejected([&] { planarPoseFromOdometry(odom); }, "odometry is in frame 'map'");
  odom.header().frame_id("odom");
  odom.pose().pose().position().z(kNaN);
  expectRejected([&] { planarPoseFromOdometry(odom); }, "pose.position.z is not finite");
}

// --- Waypoint inputs ---------------------------------------------------------------------

TEST(MessageConversionsWaypoints, CountIsBetweenOneAndTheLimit) {
  EXPECT_NO_THROW(requireCount(1, 1, "path", "poses", "max_path_poses"));
  expectRejected([] { requireCount(0, 5, "path", "poses", "max_path_poses"); }, "path is empty");
  expectRejected([] { requireCount(11, 5, "path", "poses", "max_path_poses"); },
                 "path has 11 poses, more than max_path_poses = 5");
  expectRejected([] { requireCount(3, 2, "speed array", "entries", "max_waypoints"); },
                 "speed array has 3 entries, more than max_waypoints = 2");
}

TEST(MessageConversionsWaypoints, SpeedsAreFiniteAndNotNegative) {
  std_msgs::msg::Float32MultiArray speeds;
  speeds.data({0.5f, 0.0f, 0.25f});  // all exact in float
  EXPECT_EQ(speedsFromArray(speeds), (std::vector<double>{0.5, 0.0, 0.25}));
  speeds.data({});
  EXPECT_TRUE(speedsFromArray(speeds).empty());  // the length is the caller's check
  speeds.data({0.5f, -0.1f});
  expectRejected([&] { speedsFromArray(speeds); }, "speeds[1] = -0.1");
  speeds.data({0.5f, 0.5f, std::numeric_limits<float>::quiet_NaN()});
  expectRejected([&] { speedsFromArray(speeds); }, "speeds[2] is not finite");
  speeds.data({std::numeric_limits<float>::infinity()});
  expectRejected([&] { speedsFromArray(speeds); }, "speeds[0] is not finite");
}

// --- Point clouds ------------------------------------------------------------------------

TEST(MessageConversionsCloud, PointCloudDataIsCopiedFieldByField) {
  PointCloudData cloud;
  cloud.stamp_sec = 42;
  cloud.stamp_nanosec = 100000000;
  cloud.frame_id = "os_sensor";
  cloud.height = 2;
  cloud.width = 3;
  // The layout of an Ouster-like point: x@0, y@4, z@8, intensity@12 float32 (7), ring@16 uint16
  // (4), 20 bytes a point.
  for (const auto& [name, offset, type] :
       {std::tuple<const char*, std::uint32_t, std::uint8_t>{"x", 0, 7},
        {"y", 4, 7},
        {"z", 8, 7},
        {"intensity", 12, 7},
        {"ring", 16, 4}}) {
    cloud.fields.push_back(PointFieldData{name, offset, type, 1});
  }
  cloud.point_step = 20;
  cloud.row_step = 3 * cloud.point_step;
  cloud.data.resize(2 * 3 * cloud.point_step);
  for (std::size_t i = 0; i < cloud.data.size(); ++i) {
    cloud.data[i] = static_cast<std::uint8_t>(i * 7);
  }
  cloud.is_dense = false;

  const sensor_msgs::msg::PointCloud2 msg = toPointCloud2(cloud);
  EXPECT_EQ(msg.header().stamp().sec(), 42);
  EXPECT_EQ(msg.header().stamp().nanosec(), 100000000u);
  EXPECT_EQ(msg.header().frame_id(), "os_sensor");
  EXPECT_EQ(msg.height(), 2u);
  EXPECT_EQ(msg.width(), 3u);
  EXPECT_FALSE(msg.is_bigendian());
  EXPECT_EQ(msg.point_step(), 20u);
  EXPECT_EQ(msg.row_step(), 60u);
  EXPECT_FALSE(msg.is_dense());
  EXPECT_EQ(msg.data(), cloud.data);
  const struct {
    const char* name;
    std::uint32_t offset;
    std::uint8_t datatype;
  } expected[] = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 7}, {"ring", 16, 4}};
  ASSERT_EQ(msg.fields().size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(msg.fields()[i].name(), expected[i].name);
    EXPECT_EQ(msg.fields()[i].offset(), expected[i].offset);
    EXPECT_EQ(msg.fields()[i].datatype(), expected[i].datatype);
    EXPECT_EQ(msg.fields()[i].count(), 1u);
  }
}

TEST(MessageConversionsCloud, PointCloud2ToPointCloudDataKeepsEveryFieldAndByte) {
  sensor_msgs::msg::PointCloud2 m;
  m.header().frame_id("os_sensor");
  m.header().stamp().sec(7);
  m.header().stamp().nanosec(8);
  m.height(2);
  m.width(3);
  for (const auto& [name, offset, type] :
       std::vector<std::tuple<const char*, std::uint32_t, std::uint8_t>>{
           {"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"ring", 12, 4}}) {
    sensor_msgs::msg::PointField f;
    f.name(name);
    f.offset(offset);
    f.datatype(type);
    f.count(1);
    m.fields().push_back(f);
  }
  m.is_bigendian(false);
  m.point_step(16);
  m.row_step(50);  // deliberately inconsistent: the conversion copies, the decoder judges
  m.data(std::vector<std::uint8_t>{1, 2, 3, 250});
  m.is_dense(true);

  const PointCloudData c = toPointCloudData(m);
  EXPECT_EQ(c.frame_id, "os_sensor");
  EXPECT_EQ(c.stamp_sec, 7);
  EXPECT_EQ(c.stamp_nanosec, 8u);
  EXPECT_EQ(c.height, 2u);
  EXPECT_EQ(c.width, 3u);
  ASSERT_EQ(c.fields.size(), 4u);
  EXPECT_EQ(c.fields[3].name, "ring");
  EXPECT_EQ(c.fields[3].offset, 12u);
  EXPECT_EQ(c.fields[3].datatype, 4);
  EXPECT_EQ(c.fields[3].count, 1u);
  EXPECT_FALSE(c.is_bigendian);
  EXPECT_EQ(c.point_step, 16u);
  EXPECT_EQ(c.row_step, 50u);
  EXPECT_EQ(c.data, (std::vector<std::uint8_t>{1, 2, 3, 250}));
  EXPECT_TRUE(c.is_dense);

  // The header alone (perception borrows the bytes from the message): all but data.
  const PointCloudData h = toPointCloudHeader(m);
  EXPECT_EQ(h.frame_id, "os_sensor");
  EXPECT_EQ(h.stamp_nanosec, 8u);
  EXPECT_EQ(h.width, 3u);
  ASSERT_EQ(h.fields.size(), 4u);
  EXPECT_EQ(h.fields[3].name, "ring");
  EXPECT_EQ(h.row_step, 50u);
  EXPECT_TRUE(h.is_dense);
  EXPECT_TRUE(h.data.empty());

  // And back: the same message.
  const auto back = toPointCloud2(c);
  EXPECT_EQ(back.header().frame_id(), "os_sensor");
  EXPECT_EQ(back.header().stamp().nanosec(), 8u);
  EXPECT_EQ(back.row_step(), 50u);
  EXPECT_TRUE(back.is_dense());
  EXPECT_EQ(back.data(), m.data());
  ASSERT_EQ(back.fields().size(), 4u);
  EXPECT_EQ(back.fields()[3].name(), "ring");
  EXPECT_EQ(back.fields()[3].datatype(), 4);
}

// --- Log number format -------------------------------------------------------------------

TEST(TextFormatConversion, FixedHasTheRequestedDecimals) {
  EXPECT_EQ(text_format::fixed(3.14159), "3.14");  // default: 2 decimals
  EXPECT_EQ(text_format::fixed(3.14159, 3), "3.142");
  EXPECT_EQ(text_format::fixed(2.0, 1), "2.0");
  EXPECT_EQ(text_format::fixed(-2.345678, 2), "-2.35");
  EXPECT_EQ(text_format::fixed(1234.5, 1), "1234.5");  // never switches to scientific
}

}  // namespace
}  // namespace orchard_nav::components::msg_conv
