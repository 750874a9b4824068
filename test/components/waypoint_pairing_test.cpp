// WaypointPairing: the newest PoseArray and speed array are paired when their lengths agree,
// and a pair is used once.
#include "orchard_nav/components/waypoint_pairing.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace {

using orchard_nav::components::WaypointPairing;

WaypointPairing::Poses poses(std::size_t n) {
  auto msg = std::make_shared<geometry_msgs::msg::PoseArray>();
  msg->poses().resize(n);
  for (std::size_t i = 0; i < n; ++i) msg->poses()[i].position().x(static_cast<double>(i));
  return msg;
}

WaypointPairing::Speeds speeds(std::size_t n, float value = 0.5f) {
  auto msg = std::make_shared<std_msgs::msg::Float32MultiArray>();
  msg->data().assign(n, value);
  return msg;
}

TEST(WaypointPairing, PairsHalvesOfEqualLengthInEitherOrder) {
  WaypointPairing pairing;
  pairing.setSpeeds(speeds(3));
  EXPECT_FALSE(pairing.take().has_value());  // poses missing
  const auto p = poses(3);
  pairing.setPoses(p);
  const auto pair = pairing.take();
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->poses, p);
  EXPECT_EQ(pair->speeds->data().size(), 3u);
}

TEST(WaypointPairing, APairIsUsedOnce) {
  WaypointPairing pairing;
  pairing.setPoses(poses(2));
  pairing.setSpeeds(speeds(2));
  ASSERT_TRUE(pairing.take().has_value());
  EXPECT_FALSE(pairing.take().has_value());
  pairing.setSpeeds(speeds(2));  // one new half is not a new pair
  EXPECT_FALSE(pairing.take().has_value());
}

TEST(WaypointPairing, AMismatchWaitsForAMatchingHalf) {
  WaypointPairing pairing;
  pairing.setPoses(poses(3));
  pairing.setSpeeds(speeds(2));
  EXPECT_TRUE(pairing.mismatched());
  EXPECT_EQ(pairing.poseCount(), 3u);
  EXPECT_EQ(pairing.speedCount(), 2u);
  EXPECT_FALSE(pairing.take().has_value());
  pairing.setSpeeds(speeds(3, 0.25f));  // the newest speeds replace the unpaired ones
  EXPECT_FALSE(pairing.mismatched());
  const auto pair = pairing.take();
  ASSERT_TRUE(pair.has_value());
  EXPECT_FLOAT_EQ(pair->speeds->data()[0], 0.25f);
}

TEST(WaypointPairing, ARefusedHalfIsNotPairedLater) {
  WaypointPairing pairing;
  pairing.setPoses(poses(2));
  pairing.clearPoses();  // e.g. the node refused a newer PoseArray after this one
  pairing.setSpeeds(speeds(2));
  EXPECT_FALSE(pairing.take().has_value());
  pairing.setPoses(poses(2));
  pairing.clear();  // reset
  EXPECT_FALSE(pairing.take().has_value());
  EXPECT_EQ(pairing.poseCount(), 0u);
  EXPECT_EQ(pairing.speedCount(), 0u);
}

}  // namespace
