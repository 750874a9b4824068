// PoseBuffer: interpolation, yaw wrap, tolerance, ordering and trimming.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "orchard_nav/perception/pose_buffer.hpp"

namespace orchard_nav::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::int64_t kMs = 1'000'000;

StampedPose planar(std::int64_t stamp_ns, double x, double y, double yaw) {
  StampedPose p;
  p.stamp_ns = stamp_ns;
  p.position = Eigen::Vector3d(x, y, 0.0);
  p.orientation = quaternionFromRpy(0.0, 0.0, yaw);
  return p;
}

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d forward = q * Eigen::Vector3d::UnitX();
  return std::atan2(forward.y(), forward.x());
}

TEST(PoseBuffer, ToNanoseconds) {
  EXPECT_EQ(toNanoseconds(12, 345), 12'000'000'345);
  EXPECT_EQ(toNanoseconds(-1, 500'000'000), -500'000'000);
}

TEST(PoseBuffer, InterpolatesPositionAndYawLinearly) {
  PoseBuffer buffer;
  buffer.insert(planar(1000 * kMs, 0.0, 0.0, 0.0));
  buffer.insert(planar(1100 * kMs, 1.0, -2.0, 0.4));
  // 25 ms of 100: s = 0.25 -> x = 0.25, y = -0.5, yaw = 0.1 (slerp about one axis is linear).
  const PoseLookup r = buffer.lookup(1025 * kMs, 50 * kMs);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.pose.position.x(), 0.25, 1e-12);
  EXPECT_NEAR(r.pose.position.y(), -0.5, 1e-12);
  EXPECT_NEAR(yawOf(r.pose.orientation), 0.1, 1e-9);
  EXPECT_EQ(r.pose.stamp_ns, 1025 * kMs);
}

TEST(PoseBuffer, YawInterpolationTakesTheShortWayAcrossPi) {
  PoseBuffer buffer;
  const double a = 179.0 * kPi / 180.0;
  const double b = -179.0 * kPi / 180.0;
  buffer.insert(planar(0, 0.0, 0.0, a));
  buffer.insert(planar(100 * kMs, 0.0, 0.0, b));
  // Half way: 180 deg (the 2-degree way), not 0 deg (the 358-degree way).
  const PoseLookup mid = buffer.lookup(50 * kMs, 50 * kMs);
  ASSERT_TRUE(mid.ok());
  EXPECT_NEAR(std::fabs(yawOf(mid.pose.orientation)), kPi, 1e-9);
  // A quarter: 179.5 deg.
  const PoseLookup quarter = buffer.lookup(25 * kMs, 50 * kMs);
  ASSERT_TRUE(quarter.ok());
  EXPECT_NEAR(yawOf(quarter.pose.orientation), 179.5 * kPi / 180.0, 1e-9);
}

TEST(PoseBuffer, ExactStampReturnsThatPose) {
  PoseBuffer buffer;
  buffer.insert(planar(0, 1.0, 2.0, 0.3));
  buffer.insert(planar(100 * kMs, 5.0, 6.0, 0.7));
  const PoseLookup r = buffer.lookup(100 * kMs, 0);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_DOUBLE_EQ(r.pose.position.x(), 5.0);
  EXPECT_NEAR(yawOf(r.pose.orientation), 0.7, 1e-12);
}

TEST(PoseBuffer, GapLargerThanTwiceTheToleranceFails) {
  PoseBuffer buffer;
  buffer.insert(planar(0, 0.0, 0.0, 0.0));
  buffer.insert(planar(1000 * kMs, 1.0, 0.0, 0.0));
  // 500 ms from each pose, tolerance 100 ms: no pose is close enough.
  const PoseLookup r = buffer.lookup(500 * kMs, 100 * kMs);
  EXPECT_EQ(r.error, PoseLookupError::kOutOfTolerance);
  EXPECT_NE(r.message.find("no pose within 0.1 s"), std::string::npos) << r.message;
  // 90 ms from the first: interpolated, x = 0.09.
  const PoseLookup near = buffer.lookup(90 * kMs, 100 * kMs);
  ASSERT_TRUE(near.ok());
  EXPECT_NEAR(near.pose.position.x(), 0.09, 1e-12);
}

TEST(PoseBuffer, OutsideTheSpanHoldsTheEndPoseWithinTolerance) {
  PoseBuffer buffer;
  buffer.insert(planar(1000 * kMs, 1.0, 0.0, 0.0));
  buffer.insert(planar(1100 * kMs, 2.0, 0.0, 0.0));
  const PoseLookup after = buffer.lookup(1130 * kMs, 50 * kMs);
  ASSERT_TRUE(after.ok());
  EXPECT_DOUBLE_EQ(after.pose.position.x(), 2.0);  // held, not extrapolated to 2.3
  const PoseLookup before = buffer.lookup(960 * kMs, 50 * kMs);
  ASSERT_TRUE(before.ok());
  EXPECT_DOUBLE_EQ(before.pose.position.x(), 1.0);
  EXPECT_EQ(buffer.lookup(1151 * kMs, 50 * kMs).error, PoseLookupError::kOutOfTolerance);
  EXPECT_EQ(buffer.lookup(949 * kMs, 50 * kMs).error, PoseLookupError::kOutOfTolerance);
}

TEST(PoseBuffer, EmptyBufferFails) {
  PoseBuffer buffer;
  const PoseLookup r = buffer.lookup(0, 1'000'000'000);
  EXPECT_EQ(r.error, PoseLookupError::kEmpty);
  EXPECT_FALSE(r.message.empty());
}

TEST(PoseBuffer, OutOfOrderInsertAndReplacement) {
  PoseBuffer buffer;
  buffer.insert(planar(200 * kMs, 2.0, 0.0, 0.0));
  buffer.insert(planar(0, 0.0, 0.0, 0.0));
  buffer.insert(planar(100 * kMs, 9.0, 0.0, 0.0));
  buffer.insert(planar(100 * kMs, 1.0, 0.0, 0.0));  // replaces the 9.0
  EXPECT_EQ(buffer.size(), 3U);
  // Between 100 ms (x 1) and 200 ms (x 2): 150 ms -> 1.5.
  const PoseLookup r = buffer.lookup(150 * kMs, 60 * kMs);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.pose.position.x(), 1.5, 1e-12);
}

TEST(PoseBuffer, DropsPosesOlderThanTheHistory) {
  PoseBuffer::Parameters parameters;
  parameters.history_s = 1.0;
  PoseBuffer buffer(parameters);
  for (int i = 0; i <= 30; ++i) {
    buffer.insert(planar(i * 100 * kMs, i, 0.0, 0.0));  // 0 .. 3 s at 10 Hz
  }
  // Kept: stamps >= 3.0 - 1.0 = 2.0 s, i.e. i = 20 .. 30: 11 poses.
  EXPECT_EQ(buffer.size(), 11U);
  EXPECT_EQ(buffer.lookup(1500 * kMs, 100 * kMs).error, PoseLookupError::kOutOfTolerance);
}

TEST(PoseBuffer, JumpBackInTimeRestartsTheBuffer) {
  PoseBuffer::Parameters parameters;
  parameters.history_s = 1.0;
  PoseBuffer buffer(parameters);
  for (int i = 0; i < 10; ++i) {
    buffer.insert(planar((100 + i) * 100 * kMs, i, 0.0, 0.0));  // 10.0 .. 10.9 s
  }
  // A simulation restart: 0.5 s is 10.4 s before the newest pose, beyond the 1 s history.
  buffer.insert(planar(500 * kMs, 42.0, 0.0, 0.0));
  EXPECT_EQ(buffer.size(), 1U);
  const PoseLookup r = buffer.lookup(500 * kMs, 0);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_DOUBLE_EQ(r.pose.position.x(), 42.0);
  // An out-of-order pose within the history is not a jump: 0.45 s joins the buffer.
  buffer.insert(planar(450 * kMs, 41.0, 0.0, 0.0));
  EXPECT_EQ(buffer.size(), 2U);
}

TEST(PoseBuffer, CapsTheNumberOfPoses) {
  PoseBuffer::Parameters parameters;
  parameters.max_poses = 4;
  PoseBuffer buffer(parameters);
  for (int i = 0; i < 10; ++i) {
    buffer.insert(planar(i * kMs, i, 0.0, 0.0));
  }
  EXPECT_EQ(buffer.size(), 4U);
}

TEST(PoseBuffer, FullThreeDimensionalPose) {
  PoseBuffer buffer;
  StampedPose a = planar(0, 0.0, 0.0, 0.0);
  StampedPose b = planar(100 * kMs, 0.0, 0.0, 0.0);
  b.position.z() = 1.0;
  b.orientation = quaternionFromRpy(0.0, 0.2, 0.0);
  buffer.insert(a);
  buffer.insert(b);
  const PoseLookup r = buffer.lookup(50 * kMs, 50 * kMs);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.pose.position.z(), 0.5, 1e-12);
  // Pitch 0.1 about +y: the forward axis becomes (cos 0.1, 0, -sin 0.1).
  const Eigen::Vector3d forward = r.pose.orientation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(forward.x(), std::cos(0.1), 1e-9);
  EXPECT_NEAR(forward.z(), -std::sin(0.1), 1e-9);
}

TEST(PoseBuffer, RejectsInvalidInput) {
  PoseBuffer buffer;
  StampedPose bad = planar(0, 0.0, 0.0, 0.0);
  bad.position.x() = std::nan("");
  EXPECT_THROW(buffer.insert(bad), std::invalid_argument);
  bad = planar(0, 0.0, 0.0, 0.0);
  bad.orientation.coeffs() << 0.0, 0.0, 0.0, 2.0;
  EXPECT_THROW(buffer.insert(bad), std::invalid_argument);
  EXPECT_THROW((void)buffer.lookup(0, -1), std::invalid_argument);
  PoseBuffer::Parameters parameters;
  parameters.history_s = 0.0;
  EXPECT_THROW(PoseBuffer{parameters}, std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::perception
