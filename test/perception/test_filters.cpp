// The library's private stages (region filters, pre-decimation, PCL voxel grid and
// isolated-return removal) on point sets small enough to know the answer by hand, and the
// isolated-return removal against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "isolated_returns.hpp"
#include "pcl_filters.hpp"
#include "region_filters.hpp"

namespace orchard_nav::perception::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RegionFilters, MountingTransformThenCropAndSelfFilter) {
  // Sensor 1 m up, yawed +90 deg: its +x is base_link's +y.
  const Eigen::Isometry3d mount = mountingTransform(MountingPose{0.0, 0.0, 1.0, 0.0, 0.0, kPi / 2});
  const AxisBox crop{-5.0, 5.0, -5.0, 5.0, -1.0, 2.0};
  const AxisBox self{-0.5, 0.5, -0.5, 0.5, 0.0, 1.5};
  const std::vector<Point3f> sensor = {
      {2.0F, 0.0F, 0.0F},   // -> base (0, 2, 1): kept
      {0.0F, -3.0F, 0.5F},  // -> base (3, 0, 1.5): kept
      {9.0F, 0.0F, 0.0F},   // -> base (0, 9, 1): outside the crop (y > 5)
      {0.0F, 0.0F, -2.5F},  // -> base (0, 0, -1.5): outside the crop (z < -1)
      {0.2F, 0.1F, 0.0F}};  // -> base (-0.1, 0.2, 1): inside the self filter
  std::vector<Point3f> base;
  transformAndCrop(sensor, mount, 0.0, crop, self, base);
  ASSERT_EQ(base.size(), 2U);
  EXPECT_NEAR(base[0].x, 0.0F, 1e-6F);
  EXPECT_NEAR(base[0].y, 2.0F, 1e-6F);
  EXPECT_NEAR(base[0].z, 1.0F, 1e-6F);
  EXPECT_NEAR(base[1].x, 3.0F, 1e-6F);
  EXPECT_NEAR(base[1].y, 0.0F, 1e-6F);
  EXPECT_NEAR(base[1].z, 1.5F, 1e-6F);

  // A disabled (all-zero) self filter keeps the last point.
  transformAndCrop(sensor, mount, 0.0, crop, AxisBox{}, base);
  EXPECT_EQ(base.size(), 3U);

  // min_range 0.3: the last point (|p| = 0.224) goes even without a self filter, and so does
  // a driver's "no return" point at the sensor origin.
  std::vector<Point3f> with_origin = sensor;
  with_origin.push_back(Point3f{0.0F, 0.0F, 0.0F});
  transformAndCrop(with_origin, mount, 0.3, crop, AxisBox{}, base);
  EXPECT_EQ(base.size(), 2U);
}

TEST(RegionFilters, MountingPitchTiltsTheForwardAxisDown) {
  // Pitch +0.1 rad (REP 103: positive pitch points +x down): sensor (10, 0, 0) is at
  // base (10 cos 0.1, 0, -10 sin 0.1).
  const Eigen::Isometry3d mount = mountingTransform(MountingPose{0.0, 0.0, 0.0, 0.0, 0.1, 0.0});
  const Eigen::Vector3d p = mount * Eigen::Vector3d(10.0, 0.0, 0.0);
  EXPECT_NEAR(p.x(), 10.0 * std::cos(0.1), 1e-12);
  EXPECT_NEAR(p.z(), -10.0 * std::sin(0.1), 1e-12);
}

TEST(ThinScanLines, KeepsPointsAtLeastTheSpacingApart) {
  // A ring sampled every 1 cm along x, then a jump to another ring 1 m away.
  std::vector<Point3f> points;
  for (int i = 0; i <= 20; ++i) {
    points.push_back(Point3f{0.01F * i, 0.0F, 0.0F});
  }
  points.push_back(Point3f{0.0F, 1.0F, 0.0F});
  points.push_back(Point3f{0.02F, 1.0F, 0.0F});
  // Spacing 0.045: from x = 0 the next kept is the first at >= 0.045, i.e. 0.05, then 0.10,
  // 0.15, 0.20 (5 points); the jump is kept; the point 2 cm after it is not.
  thinScanLines(points, 0.045);
  ASSERT_EQ(points.size(), 6U);
  EXPECT_FLOAT_EQ(points[1].x, 0.05F);
  EXPECT_FLOAT_EQ(points[4].x, 0.20F);
  EXPECT_FLOAT_EQ(points[5].y, 1.0F);
}

TEST(ThinScanLines, ZeroSpacingKeepsEverything) {
  std::vector<Point3f> points = {{0.0F, 0.0F, 0.0F}, {0.0F, 0.0F, 0.0F}, {1.0F, 0.0F, 0.0F}};
  thinScanLines(points, 0.0);
  EXPECT_EQ(points.size(), 3U);
  std::vector<Point3f> empty;
  thinScanLines(empty, 0.05);
  EXPECT_TRUE(empty.empty());
}

TEST(CapPoints, UniformStride) {
  std::vector<Point3f> points;
  for (int i = 0; i < 10; ++i) {
    points.push_back(Point3f{static_cast<float>(i), 0.0F, 0.0F});
  }
  capPoints(points, 3);  // stride ceil(10 / 3) = 4: indices 0, 4, 8
  ASSERT_EQ(points.size(), 3U);
  EXPECT_EQ(points[0].x, 0.0F);
  EXPECT_EQ(points[1].x, 4.0F);
  EXPECT_EQ(points[2].x, 8.0F);
}

TEST(PclFilters, VoxelGridReturnsCentroids) {
  PclFilters filters(0.1);
  // Two points in voxel [0, 0.1)^3 and one in [0.5, 0.6) x [0, 0.1) x [0, 0.1).
  std::vector<Point3f> points = {
      {0.02F, 0.02F, 0.02F}, {0.06F, 0.04F, 0.08F}, {0.55F, 0.05F, 0.05F}};
  filters.voxelize(points);
  ASSERT_EQ(points.size(), 2U);
  std::sort(points.begin(), points.end(),
            [](const Point3f& a, const Point3f& b) { return a.x < b.x; });
  EXPECT_NEAR(points[0].x, 0.04F, 1e-6F);
  EXPECT_NEAR(points[0].y, 0.03F, 1e-6F);
  EXPECT_NEAR(points[0].z, 0.05F, 1e-6F);
  EXPECT_NEAR(points[1].x, 0.55F, 1e-6F);
}

TEST(IsolatedReturnFilter, NeedsMinNeighborsOthersInRadius) {
  // Five points 0.1 m apart on a line, plus one 1 m away. Radius 0.25, at least 3 others:
  // the ends have 2 (at 0.1 and 0.2), the next ones 3, the middle 4, the far point 0.
  std::vector<Point3f> points;
  for (int i = 0; i < 5; ++i) {
    points.push_back(Point3f{0.1F * i, 0.0F, 0.0F});
  }
  points.push_back(Point3f{1.4F, 0.0F, 0.0F});
  IsolatedReturnFilter three(0.25, 3);
  std::vector<Point3f> kept = points;
  three.apply(kept);
  ASSERT_EQ(kept.size(), 3U);
  EXPECT_NEAR(kept[0].x, 0.1F, 1e-6F);
  EXPECT_NEAR(kept[2].x, 0.3F, 1e-6F);

  IsolatedReturnFilter two(0.25, 2);  // the line ends stay, the far point goes
  kept = points;
  two.apply(kept);
  EXPECT_EQ(kept.size(), 5U);

  IsolatedReturnFilter off(0.25, 0);  // 0 disables the stage
  kept = points;
  off.apply(kept);
  EXPECT_EQ(kept.size(), 6U);
}

TEST(IsolatedReturnFilter, NeighboursAcrossCellBordersAndNegativeCoordinates) {
  // Cells have edge 0.3: these pairs straddle the borders at 0, -0.3 and 0.3 on each axis.
  const std::vector<Point3f> points = {{-0.01F, 0.0F, 0.0F},  {0.01F, 0.0F, 0.0F},
                                       {5.0F, -0.31F, 1.0F},  {5.0F, -0.29F, 1.0F},
                                       {-3.0F, 2.0F, 0.299F}, {-3.0F, 2.0F, 0.301F}};
  IsolatedReturnFilter one(0.3, 1);
  std::vector<Point3f> kept = points;
  one.apply(kept);
  EXPECT_EQ(kept.size(), 6U);
}

// Counts by brute force: the definition, with no spatial structure.
std::vector<Point3f> keptByBruteForce(const std::vector<Point3f>& points, float radius,
                                      int min_neighbors) {
  std::vector<Point3f> kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    int others = 0;
    for (std::size_t j = 0; j < points.size(); ++j) {
      const float dx = points[j].x - points[i].x;
      const float dy = points[j].y - points[i].y;
      const float dz = points[j].z - points[i].z;
      others += (j != i && dx * dx + dy * dy + dz * dz <= radius * radius) ? 1 : 0;
    }
    if (others >= min_neighbors) {
      kept.push_back(points[i]);
    }
  }
  return kept;
}

TEST(IsolatedReturnFilter, MatchesBruteForceOnRandomClouds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coordinate(-2.0F, 2.0F);
  for (int min_neighbors : {1, 2, 5}) {
    std::vector<Point3f> points(1500);
    for (Point3f& p : points) {
      p = Point3f{coordinate(rng), coordinate(rng), 0.25F * coordinate(rng)};
    }
    const std::vector<Point3f> expected = keptByBruteForce(points, 0.2F, min_neighbors);
    ASSERT_GT(expected.size(), 0U);
    ASSERT_LT(expected.size(), points.size());  // both outcomes occur
    IsolatedReturnFilter filter(0.2, min_neighbors);
    filter.apply(points);
    ASSERT_EQ(points.size(), expected.size()) << "min_neighbors " << min_neighbors;
    for (std::size_t i = 0; i < points.size(); ++i) {  // same points, same order
      EXPECT_EQ(points[i].x, expected[i].x);
      EXPECT_EQ(points[i].y, expected[i].y);
      EXPECT_EQ(points[i].z, expected[i].z);
    }
  }
}

}  // namespace
}  // namespace orchard_nav::perception::detail
