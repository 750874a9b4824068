// GroundFilter on hand-made point sets whose ground/obstacle labels are known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "orchard_nav/perception/ground_filter.hpp"

namespace orchard_nav::perception {
namespace {

constexpr double kSlope = 5.0 * 3.14159265358979323846 / 180.0;

float groundZ(float x) { return static_cast<float>(std::tan(kSlope)) * x; }

AxisBox region() { return AxisBox{-10.0, 10.0, -10.0, 10.0, -3.0, 3.0}; }

// Ground samples every 0.1 m on the 5-degree slope with a deterministic +-1 cm ripple.
std::vector<Point3f> slopedGround() {
  std::vector<Point3f> points;
  for (int i = -95; i <= 95; ++i) {
    for (int j = -95; j <= 95; ++j) {
      const float x = 0.1F * i;
      const float y = 0.1F * j;
      const float ripple = 0.01F * static_cast<float>(((i * 7 + j * 13) % 3) - 1);
      points.push_back(Point3f{x, y, groundZ(x) + ripple});
    }
  }
  return points;
}

TEST(GroundFilter, RemovesASlopedGroundCompletely) {
  GroundFilter filter(GroundParameters{}, region());
  std::vector<Point3f> points = slopedGround();
  filter.removeGround(points);
  EXPECT_TRUE(points.empty()) << points.size() << " ground points left";
  // The estimate follows the slope: at x = 5 the ground is 5 tan 5deg = 0.437 m; the rank-3
  // value of a 0.5 m cell lies between the cell's lowest (-1 cm ripple) and highest sample.
  EXPECT_NEAR(filter.groundHeightAt(5.05F, 0.05F), groundZ(5.05F), 0.06);
}

TEST(GroundFilter, KeepsAnObstacleTopWithNoGroundBelowIt) {
  // A 2 x 2 m roof 1 m above the slope at x in [2, 4], y in [-1, 1]: its cells hold no ground
  // point at all (it hides the ground), which a per-cell minimum would call ground.
  std::vector<Point3f> points;
  for (const Point3f& p : slopedGround()) {
    if (!(p.x >= 2.0F && p.x <= 4.0F && p.y >= -1.0F && p.y <= 1.0F)) {
      points.push_back(p);
    }
  }
  std::size_t roof = 0;
  for (int i = 0; i <= 20; ++i) {
    for (int j = -10; j <= 10; ++j) {
      const float x = 2.0F + 0.1F * i;
      points.push_back(Point3f{x, 0.1F * j, groundZ(x) + 1.0F});
      ++roof;
    }
  }
  GroundFilter filter(GroundParameters{}, region());
  filter.removeGround(points);
  ASSERT_EQ(points.size(), roof);
  for (const Point3f& p : points) {
    EXPECT_NEAR(p.z - groundZ(p.x), 1.0F, 1e-5F);
  }
}

TEST(GroundFilter, RankIgnoresAFewLowOutliers) {
  // Two returns 0.5 m below the ground in the cell [0, 0.5) x [0, 0.5).
  std::vector<Point3f> points = slopedGround();
  points.push_back(Point3f{0.21F, 0.22F, -0.5F});
  points.push_back(Point3f{0.31F, 0.32F, -0.5F});
  {
    GroundParameters rank3;  // default rank 3: the third-lowest z is ground
    GroundFilter filter(rank3, region());
    std::vector<Point3f> copy = points;
    filter.removeGround(copy);
    EXPECT_TRUE(copy.empty()) << copy.size() << " points left";
  }
  {
    // With rank 1 the outlier is the cell's ground, so at least the 25 ground samples of that
    // cell, 0.5 m above it, count as obstacles: the rank is what prevents this. The envelope
    // carries the dip to the cells around, rising tan(15 deg) * 0.5 = 0.134 m per cell while
    // the ground rises at most 0.044 m per cell, so from 5 cells on the dip is gone:
    // G + 0.15 >= -0.5 + 5 * 0.134 + 0.15 = 0.32, above any ground sample 5 cells uphill
    // (z <= tan(5 deg) * 2.9 + 0.01 = 0.26).
    GroundParameters rank1;
    rank1.rank = 1;
    GroundFilter filter(rank1, region());
    std::vector<Point3f> copy = points;
    filter.removeGround(copy);
    EXPECT_GE(copy.size(), 25U);
    for (const Point3f& p : copy) {
      EXPECT_LT(std::fabs(p.x - 0.25F), 2.5F);
      EXPECT_LT(std::fabs(p.y - 0.25F), 2.5F);
    }
  }
}

TEST(GroundFilter, PointsOutsideTheGridAreKept) {
  GroundFilter filter(GroundParameters{}, region());
  std::vector<Point3f> points = {Point3f{50.0F, 0.0F, 0.0F}};
  filter.removeGround(points);
  EXPECT_EQ(points.size(), 1U);
}

TEST(GroundFilter, RejectsBadParameters) {
  GroundParameters p;
  p.cell_size = 0.0;
  EXPECT_THROW(GroundFilter(p, region()), std::invalid_argument);
  p = GroundParameters{};
  p.rank = 0;
  EXPECT_THROW(GroundFilter(p, region()), std::invalid_argument);
  p = GroundParameters{};
  p.cell_size = 0.05;
  const AxisBox huge{-1000.0, 1000.0, -1000.0, 1000.0, -1.0, 1.0};
  try {
    GroundFilter filter(p, huge);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cell_size"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orchard_nav::perception
