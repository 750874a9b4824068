// The planner node's message conversions, without DDS: PointCloud2 decoding and its layout
// checks, task paths from Path and PoseArray + speeds, odometry, and the published paths (time
// conversions are tested in message_conversions_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "conversion_test_support.hpp"
#include "planner_conversions.hpp"
#include "planner_test_messages.hpp"

namespace orchard_nav {
namespace {

namespace conv = components::planner_conversions;
using test::makeCloud;
using test::makeXyzCloud;
using test::rejection;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PlannerCloudDecoding, PackedXyzDecodes) {
  const auto decoded = conv::decodeObstacleCloud(makeXyzCloud({{1, 2, 3}, {-4, 5.5f, 0}}), 100);
  ASSERT_EQ(decoded.points.size(), 2u);
  EXPECT_EQ(decoded.non_finite, 0u);
  EXPECT_FLOAT_EQ(decoded.points[0].x(), 1.0f);
  EXPECT_FLOAT_EQ(decoded.points[0].y(), 2.0f);
  EXPECT_FLOAT_EQ(decoded.points[0].z(), 3.0f);
  EXPECT_FLOAT_EQ(decoded.points[1].x(), -4.0f);
  EXPECT_FLOAT_EQ(decoded.points[1].y(), 5.5f);
}

TEST(PlannerCloudDecoding, ShuffledAndExtraFieldsDecodeByName) {
  // z, intensity, x, ring, y in a 24-byte point: offsets z 0, intensity 4, x 8, ring 12, y 16.
  const auto cloud =
      makeCloud({{"z", 0}, {"intensity", 4}, {"x", 8}, {"ring", 12, 4 /* UINT16 */}, {"y", 16}}, 24,
                {{1, 2, 3}, {7, 8, 9}});
  const auto decoded = conv::decodeObstacleCloud(cloud, 100);
  ASSERT_EQ(decoded.points.size(), 2u);
  EXPECT_FLOAT_EQ(decoded.points[0].x(), 1.0f);
  EXPECT_FLOAT_EQ(decoded.points[0].y(), 2.0f);
  EXPECT_FLOAT_EQ(decoded.points[0].z(), 3.0f);
  EXPECT_FLOAT_EQ(decoded.points[1].x(), 7.0f);
  EXPECT_FLOAT_EQ(decoded.points[1].y(), 8.0f);
  EXPECT_FLOAT_EQ(decoded.points[1].z(), 9.0f);
}

TEST(PlannerCloudDecoding, OrganisedCloudReadsEveryRow) {
  // 2 rows x 2 columns: point (r, c) at r * row_step + c * point_step.
  auto cloud = makeXyzCloud({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  cloud.height(2);
  cloud.width(2);
  cloud.row_step(2 * 16);
  const auto decoded = conv::decodeObstacleCloud(cloud, 100);
  ASSERT_EQ(decoded.points.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(decoded.points[i].x(), static_cast<float>(i));
}

TEST(PlannerCloudDecoding, NonFinitePointsAreSkippedAndCounted) {
  const auto decoded = conv::decodeObstacleCloud(
      makeXyzCloud({{1, 0, 0}, {kNaN, 0, 0}, {2, kInf, 0}, {3, 0, 0}}), 100);
  ASSERT_EQ(decoded.points.size(), 2u);
  EXPECT_EQ(decoded.non_finite, 2u);
  EXPECT_FLOAT_EQ(decoded.points[0].x(), 1.0f);
  EXPECT_FLOAT_EQ(decoded.points[1].x(), 3.0f);
}

TEST(PlannerCloudDecoding, AllNonFiniteIsRejected) {
  EXPECT_TRUE(contains(rejection([] {
                         conv::decodeObstacleCloud(makeXyzCloud({{kNaN, 0, 0}, {0, 0, kNaN}}), 100);
                       }),
                       "non-finite"));
}

TEST(PlannerCloudDecoding, EmptyCloudMeansNoObstacles) {
  const auto decoded = conv::decodeObstacleCloud(makeXyzCloud({}), 100);
  EXPECT_TRUE(decoded.points.empty());
}

struct MalformedCase {
  const char* name;
  void (*corrupt)(sensor_msgs::msg::PointCloud2&);
  const char* reason;  // part of the expected message
};

class PlannerMalformedCloud : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(PlannerMalformedCloud, IsRejectedWithItsReason) {
  auto cloud = makeXyzCloud({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
  GetParam().corrupt(cloud);
  const std::string why = rejection([&] { conv::decodeObstacleCloud(cloud, 100); });
  EXPECT_TRUE(contains(why, GetParam().reason)) << "got: '" << why << "'";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PlannerMalformedCloud,
    ::testing::Values(
        MalformedCase{"missing_y",
                      [](sensor_msgs::msg::PointCloud2& c) { c.fields()[1].name("intensity"); },
                      "field 'y' is missing"},
        MalformedCase{"float64_x",
                      [](sensor_msgs::msg::PointCloud2& c) { c.fields()[0].datatype(8); },
                      "field 'x' has datatype 8"},
        MalformedCase{"zero_count",
                      [](sensor_msgs::msg::PointCloud2& c) { c.fields()[2].count(0); },
                      "field 'z' has count 0"},
        MalformedCase{"offset_past_point",
                      [](sensor_msgs::msg::PointCloud2& c) { c.fields()[2].offset(13); },
                      "does not fit in point_step"},
        MalformedCase{"huge_offset",
                      [](sensor_msgs::msg::PointCloud2& c) { c.fields()[0].offset(0xFFFFFFFEu); },
                      "does not fit in point_step"},
        MalformedCase{"row_step_wrong", [](sensor_msgs::msg::PointCloud2& c) { c.row_step(40); },
                      "row_step 40 != width * point_step = 48"},
        MalformedCase{"truncated_data",
                      [](sensor_msgs::msg::PointCloud2& c) { c.data().resize(47); },
                      "fewer than height * row_step"},
        MalformedCase{"height_lies", [](sensor_msgs::msg::PointCloud2& c) { c.height(2); },
                      "fewer than height * row_step"},
        MalformedCase{"big_endian", [](sensor_msgs::msg::PointCloud2& c) { c.is_bigendian(true); },
                      "big-endian"},
        MalformedCase{"too_many_points",
                      [](sensor_msgs::msg::PointCloud2& c) { c.height(40); },  // 3 x 40 > 100
                      "more than max_cloud_points = 100"},
        MalformedCase{"huge_dimensions",
                      [](sensor_msgs::msg::PointCloud2& c) {
                        c.width(0xFFFFFFFFu);
                        c.height(0xFFFFFFFFu);
                      },
                      "more than max_cloud_points"},
        MalformedCase{"other_frame",
                      [](sensor_msgs::msg::PointCloud2& c) { c.header().frame_id("os_sensor"); },
                      "frame 'os_sensor'"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(PlannerTaskPath, PathPositionsInOrder) {
  const auto task = conv::taskPathFromPath(test::straightPath(0.0, 2.0, 0.5), 100);
  ASSERT_EQ(task.points.size(), 5u);  // 0, 0.5, 1, 1.5, 2
  EXPECT_DOUBLE_EQ(task.points[3].x(), 1.5);
  EXPECT_DOUBLE_EQ(task.points[3].y(), 0.0);
  EXPECT_TRUE(task.speeds.empty());
}

TEST(PlannerTaskPath, BadPathsAreRejected) {
  EXPECT_TRUE(contains(rejection([] { conv::taskPathFromPath(nav_msgs::msg::Path(), 100); }),
                       "path is empty"));
  EXPECT_TRUE(contains(rejection([] { conv::taskPathFromPath(test::straightPath(0, 10, 1), 5); }),
                       "11 poses, more than max_path_poses = 5"));
  auto nan = test::straightPath(0, 2, 1);
  nan.poses()[1].pose().position().y(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(contains(rejection([&] { conv::taskPathFromPath(nan, 100); }),
                       "poses[1].position.y is not finite"));
  auto map = test::straightPath(0, 2, 1);
  map.header().frame_id("map");
  EXPECT_TRUE(contains(rejection([&] { conv::taskPathFromPath(map, 100); }), "frame 'map'"));
}

TEST(PlannerTaskPath, WaypointsCarryTheirSpeeds) {
  geometry_msgs::msg::PoseArray poses;
  poses.header().frame_id("odom");
  poses.poses().push_back(test::planarPose(1, 0));
  poses.poses().push_back(test::planarPose(2, 1));
  std_msgs::msg::Float32MultiArray speeds;
  speeds.data({0.5f, 0.0f});
  const auto task = conv::taskPathFromWaypoints(poses, speeds, 100);
  ASSERT_EQ(task.points.size(), 2u);
  EXPECT_DOUBLE_EQ(task.points[1].x(), 2.0);
  EXPECT_DOUBLE_EQ(task.points[1].y(), 1.0);
  ASSERT_EQ(task.speeds.size(), 2u);
  EXPECT_DOUBLE_EQ(task.speeds[0], 0.5);
  EXPECT_DOUBLE_EQ(task.speeds[1], 0.0);

  speeds.data({0.5f});
  EXPECT_TRUE(contains(rejection([&] { conv::taskPathFromWaypoints(poses, speeds, 100); }),
                       "2 poses but waypoint_speeds has 1"));
  speeds.data({0.5f, -0.1f});
  EXPECT_TRUE(
      contains(rejection([&] { conv::taskPathFromWaypoints(poses, speeds, 100); }), "speeds[1]"));
  speeds.data({kNaN, 0.5f});
  EXPECT_TRUE(
      contains(rejection([&] { conv::taskPathFromWaypoints(poses, speeds, 100); }), "speeds[0]"));
  speeds.data({0.5f, 0.5f});
  poses.poses()[0].position().x(std::numeric_limits<double>::infinity());
  EXPECT_TRUE(contains(rejection([&] { conv::taskPathFromWaypoints(poses, speeds, 100); }),
                       "poses[0].position.x"));
}

TEST(PlannerOdometry, PoseYawAndSpeed) {
  const auto state = conv::robotStateFromOdometry(test::odometry(1.0, -2.0, 0.5, 0.4));
  EXPECT_DOUBLE_EQ(state.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(state.pose.y, -2.0);
  EXPECT_NEAR(state.pose.theta, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(state.speed, 0.4);
}

TEST(PlannerOdometry, BadOdometryIsRejected) {
  auto odom = test::odometry(0, 0, 0, 0);
  odom.pose().pose().position().x(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(contains(rejection([&] { conv::robotStateFromOdometry(odom); }), "position.x"));
  odom = test::odometry(0, 0, 0, 0);
  odom.pose().pose().orientation().w(0.0);  // zero quaternion
  EXPECT_TRUE(contains(rejection([&] { conv::robotStateFromOdometry(odom); }), "unit quaternion"));
  odom = test::odometry(0, 0, 0, 0);
  odom.twist().twist().linear().x(std::numeric_limits<double>::infinity());
  EXPECT_TRUE(contains(rejection([&] { conv::robotStateFromOdometry(odom); }), "twist.linear.x"));
}

TEST(PlannerOutput, LocalPlanStampsAndOrientation) {
  // Two samples 0.5 s apart, the second heading +90 deg: q = (0, 0, sin 45, cos 45).
  const std::vector<planner::TrajectorySample> samples{{1.0, 2.0, 0.0, 100.25, 0.5},
                                                       {1.0, 2.5, M_PI / 2, 100.75, 0.5}};
  const auto path = conv::localPlanMessage(samples, 100.25);
  EXPECT_EQ(path.header().frame_id(), "odom");
  EXPECT_EQ(path.header().stamp().sec(), 100);
  EXPECT_EQ(path.header().stamp().nanosec(), 250000000u);
  ASSERT_EQ(path.poses().size(), 2u);
  EXPECT_EQ(path.poses()[1].header().stamp().sec(), 100);
  EXPECT_EQ(path.poses()[1].header().stamp().nanosec(), 750000000u);
  EXPECT_DOUBLE_EQ(path.poses()[1].pose().position().y(), 2.5);
  EXPECT_NEAR(path.poses()[1].pose().orientation().z(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(path.poses()[1].pose().orientation().w(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(path.poses()[0].pose().orientation().w(), 1.0, 1e-12);
}

TEST(PlannerOutput, GuidePathOrientedAlongSegments) {
  const auto path = conv::guidePathMessage({{0, 0}, {1, 0}, {1, 1}}, 5.0);
  ASSERT_EQ(path.poses().size(), 3u);
  EXPECT_NEAR(path.poses()[0].pose().orientation().w(), 1.0, 1e-12);             // along +x
  EXPECT_NEAR(path.poses()[1].pose().orientation().z(), std::sqrt(0.5), 1e-12);  // along +y
  EXPECT_NEAR(path.poses()[2].pose().orientation().z(), std::sqrt(0.5), 1e-12);  // last: kept
}

}  // namespace
}  // namespace orchard_nav
