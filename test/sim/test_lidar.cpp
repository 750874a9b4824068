// The simulated LiDAR: ranges against hand-derived geometry, cloud layout, no-return NaNs,
// beam conventions and the range-noise statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "orchard_nav/sim/lidar.hpp"
#include "sim_test_worlds.hpp"

namespace orchard_nav::sim {
namespace {

using testing::sceneWith;

LidarParameters noiseless(int beams = 64, int columns = 1024) {
  LidarParameters p;
  p.beams = beams;
  p.columns = columns;
  p.range_noise_stddev = 0.0;
  return p;
}

float floatAt(const PointCloudData& c, int ring, int column, std::uint32_t offset) {
  float v = 0.0f;
  std::memcpy(&v, c.data.data() + ring * c.row_step + column * c.point_step + offset, sizeof v);
  return v;
}

std::uint32_t uint32At(const PointCloudData& c, int ring, int column, std::uint32_t offset) {
  const std::uint8_t* p = c.data.data() + ring * c.row_step + column * c.point_step + offset;
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

std::uint16_t ringAt(const PointCloudData& c, int ring, int column) {
  const std::uint8_t* p =
      c.data.data() + ring * c.row_step + column * c.point_step + LidarPointLayout::kRing;
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

// A wall whose near face is the plane x = 9.5 (box centre x = 10, half length 0.5), 40 m wide
// and 40 m tall around the sensor height.
World wallAhead() { return sceneWith({OrientedBox{10.0, 0.0, 0.0, 0.5, 20.0, -20.0, 20.0}}, {}); }

TEST(Lidar, WallRangesFollowTheBeamAngles) {
  const Lidar lidar(noiseless());
  std::mt19937_64 rng(1);
  const LidarScan scan = lidar.scan(wallAhead(), Eigen::Isometry3d::Identity(), 0.0, rng);
  // Beam (i, j) has direction (cos e cos a, cos e sin a, sin e); it meets x = 9.5 at
  // r = 9.5 / (cos e · cos a). Ring i: e = 22.5° − i·45°/63; column j: a = π − 2πj/1024, so
  // column 512 looks straight ahead (a = 0) and column 512 + 64 at a = −π/8.
  for (const int ring : {0, 10, 31, 32, 63}) {
    const double e = (22.5 - ring * 45.0 / 63.0) * M_PI / 180.0;
    for (const int column : {512, 512 + 64, 512 - 100}) {
      const double a = M_PI - 2.0 * M_PI * column / 1024.0;
      const double expected = 9.5 / (std::cos(e) * std::cos(a));
      EXPECT_NEAR(scan.range(ring, column), expected, 2e-5) << ring << "," << column;
      EXPECT_EQ(scan.hitKind(ring, column), ObjectKind::kBox);
      // The point lies on the wall: x = 9.5 in the sensor frame.
      EXPECT_NEAR(floatAt(scan.cloud, ring, column, LidarPointLayout::kX), 9.5, 2e-5);
    }
  }
  // Straight up the ring-0 beam at column 512 has z = 9.5·tan 22.5° = 3.93503.
  EXPECT_NEAR(floatAt(scan.cloud, 0, 512, LidarPointLayout::kZ), 3.93503, 1e-4);
  // Column 0 looks backwards, away from the wall: no return.
  EXPECT_TRUE(std::isnan(scan.range(32, 0)));
}

TEST(Lidar, CylinderAtKnownDistance) {
  // Three beams over ±10°: ring 1 is horizontal. A trunk-like cylinder of r = 0.5 with its
  // axis 8 m ahead: the horizontal beam meets its surface at 8 − 0.5 = 7.5 m. Ring 0 (+10°)
  // has horizontal reach 7.5 too, so r = 7.5 / cos 10° = 7.61571 (z = 1.32 m, within the
  // cylinder height).
  LidarParameters p = noiseless(3, 1024);
  p.vertical_fov = 20.0 * M_PI / 180.0;
  const Lidar lidar(p);
  const World world = sceneWith({}, {VerticalCylinder{8.0, 0.0, 0.5, -3.0, 3.0}});
  std::mt19937_64 rng(1);
  const LidarScan scan = lidar.scan(world, Eigen::Isometry3d::Identity(), 0.0, rng);
  EXPECT_NEAR(scan.range(1, 512), 7.5, 1e-5);
  EXPECT_NEAR(scan.range(0, 512), 7.5 / std::cos(10.0 * M_PI / 180.0), 1e-5);
  EXPECT_EQ(scan.hitKind(1, 512), ObjectKind::kCylinder);
  // The cylinder subtends ±asin(0.5/8) = ±3.58° = ±10.2 columns at 1024 columns: column
  // 512 ± 10 hits, 512 ± 11 misses (0.352° per column).
  EXPECT_FALSE(std::isnan(scan.range(1, 522)));
  EXPECT_TRUE(std::isnan(scan.range(1, 523)));
  EXPECT_TRUE(std::isnan(scan.range(1, 501)));
}

TEST(Lidar, MountingPoseAndSensorPoseShiftTheRanges) {
  // The sensor 2 m ahead of the origin and 0.9 m up sees the wall at 9.5 − 2 = 7.5 m on the
  // horizontal beam.
  LidarParameters p = noiseless(3, 1024);
  const Lidar lidar(p);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(2.0, 0.0, 0.9);
  std::mt19937_64 rng(1);
  const LidarScan scan = lidar.scan(wallAhead(), pose, 0.0, rng);
  EXPECT_NEAR(scan.range(1, 512), 7.5, 1e-5);
  // Turned by +90° (facing +y) the wall lies to the sensor's right, azimuth −π/2: column 768.
  pose.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const LidarScan turned = lidar.scan(wallAhead(), pose, 0.0, rng);
  EXPECT_NEAR(turned.range(1, 768), 7.5, 1e-5);
  EXPECT_TRUE(std::isnan(turned.range(1, 512)));
}

TEST(Lidar, SweepMeasuresEachColumnFromItsOwnPose) {
  // The sensor moves 0.1 m along +x during the sweep (1 m/s at 10 Hz). Column j is measured
  // at s = j/1024 of it, from x = 0.1·s: column 512 (straight ahead, s = 0.5) sees the wall at
  // 9.5 − 0.05 = 9.45 m, at t = 0.5 · 100 ms = 50 ms after the stamp.
  const Lidar lidar(noiseless(3, 1024));
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
  end.translation().x() = 0.1;
  std::mt19937_64 rng(1);
  const LidarScan sweep =
      lidar.scanSweep(wallAhead(), Eigen::Isometry3d::Identity(), end, 2.0, rng);
  EXPECT_NEAR(sweep.range(1, 512), 9.45, 1e-5);
  // A sweep appends t (uint32 at 20) to the snapshot layout: point_step 24.
  ASSERT_EQ(sweep.cloud.fields.size(), 6u);
  EXPECT_EQ(sweep.cloud.fields[5].name, "t");
  EXPECT_EQ(sweep.cloud.fields[5].offset, 20u);
  EXPECT_EQ(sweep.cloud.fields[5].datatype, PointFieldData::kUint32);
  EXPECT_EQ(sweep.cloud.point_step, 24u);
  EXPECT_EQ(sweep.cloud.fields[4].name, "ring");
  EXPECT_EQ(ringAt(sweep.cloud, 2, 700), 2);
  EXPECT_EQ(uint32At(sweep.cloud, 1, 512, LidarPointLayout::kTime), 50000000u);
  EXPECT_EQ(uint32At(sweep.cloud, 1, 0, LidarPointLayout::kTime), 0u);
  // Column 768 (s = 0.75) looks right (−y), parallel to the wall: it sees nothing, but it
  // still carries its time, 75 ms.
  EXPECT_EQ(uint32At(sweep.cloud, 0, 768, LidarPointLayout::kTime), 75000000u);
  // A turn of 0.2 rad over the sweep: column 512 is measured after 0.1 rad of it, so the beam
  // looks 0.1 rad to the left and meets x = 9.5 at 9.5 / cos 0.1.
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.rotate(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  const LidarScan turning =
      lidar.scanSweep(wallAhead(), Eigen::Isometry3d::Identity(), turned, 2.0, rng);
  EXPECT_NEAR(turning.range(1, 512), 9.5 / std::cos(0.1), 1e-5);
}

TEST(Lidar, CloudLayoutIsOusterLike) {
  const Lidar lidar(noiseless(64, 2048));
  std::mt19937_64 rng(1);
  const LidarScan scan = lidar.scan(wallAhead(), Eigen::Isometry3d::Identity(), 12.25, rng);
  const PointCloudData& c = scan.cloud;
  EXPECT_EQ(c.height, 64u);
  EXPECT_EQ(c.width, 2048u);
  EXPECT_EQ(c.point_step, 20u);
  EXPECT_EQ(c.row_step, 20u * 2048u);
  EXPECT_EQ(c.data.size(), 20u * 2048u * 64u);
  EXPECT_FALSE(c.is_dense);
  EXPECT_FALSE(c.is_bigendian);
  EXPECT_EQ(c.frame_id, "os_sensor");
  EXPECT_EQ(c.stamp_sec, 12);
  EXPECT_EQ(c.stamp_nanosec, 250000000u);
  ASSERT_EQ(c.fields.size(), 5u);
  const char* names[] = {"x", "y", "z", "intensity", "ring"};
  const std::uint32_t offsets[] = {0, 4, 8, 12, 16};
  const std::uint8_t types[] = {PointFieldData::kFloat32, PointFieldData::kFloat32,
                                PointFieldData::kFloat32, PointFieldData::kFloat32,
                                PointFieldData::kUint16};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(c.fields[k].name, names[k]);
    EXPECT_EQ(c.fields[k].offset, offsets[k]);
    EXPECT_EQ(c.fields[k].datatype, types[k]);
    EXPECT_EQ(c.fields[k].count, 1u);
  }
  EXPECT_LE(c.fields[4].offset + 2u, c.point_step);  // every field fits in the point
  // Row i holds ring i in every column, and ring 0 is the top beam.
  for (const int ring : {0, 1, 37, 63}) {
    for (const int column : {0, 1024, 2047}) {
      EXPECT_EQ(ringAt(c, ring, column), ring);
    }
  }
  EXPECT_GT(floatAt(c, 0, 1024, LidarPointLayout::kZ), 0.0f);
  EXPECT_LT(floatAt(c, 63, 1024, LidarPointLayout::kZ), 0.0f);
  EXPECT_NEAR(lidar.elevation(0), 22.5 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(lidar.elevation(63), -22.5 * M_PI / 180.0, 1e-12);
  // Hits have a positive synthetic intensity.
  EXPECT_GT(floatAt(c, 32, 1024, LidarPointLayout::kIntensity), 0.0f);
}

TEST(Lidar, NoReturnIsNaNWithZeroIntensity) {
  const Lidar lidar(noiseless(16, 128));
  std::mt19937_64 rng(1);
  const LidarScan scan = lidar.scan(sceneWith({}, {}), Eigen::Isometry3d::Identity(), 0.0, rng);
  for (int i = 0; i < 16; ++i) {
    for (int j = 0; j < 128; ++j) {
      EXPECT_TRUE(std::isnan(scan.range(i, j)));
      EXPECT_EQ(scan.hitKind(i, j), ObjectKind::kNone);
      EXPECT_TRUE(std::isnan(floatAt(scan.cloud, i, j, LidarPointLayout::kX)));
      EXPECT_TRUE(std::isnan(floatAt(scan.cloud, i, j, LidarPointLayout::kY)));
      EXPECT_TRUE(std::isnan(floatAt(scan.cloud, i, j, LidarPointLayout::kZ)));
      EXPECT_EQ(floatAt(scan.cloud, i, j, LidarPointLayout::kIntensity), 0.0f);
    }
  }
}

TEST(Lidar, MinAndMaxRangeDropReturns) {
  LidarParameters p = noiseless(3, 1024);
  p.min_range = 10.0;  // the wall at 9.5 m is too close
  std::mt19937_64 rng(1);
  EXPECT_TRUE(std::isnan(
      Lidar(p).scan(wallAhead(), Eigen::Isometry3d::Identity(), 0.0, rng).range(1, 512)));
  p.min_range = 0.3;
  p.max_range = 9.0;  // the wall at 9.5 m is too far
  EXPECT_TRUE(std::isnan(
      Lidar(p).scan(wallAhead(), Eigen::Isometry3d::Identity(), 0.0, rng).range(1, 512)));
}

TEST(Lidar, RangeNoiseHasTheConfiguredSpread) {
  LidarParameters p = noiseless(64, 1024);
  p.range_noise_stddev = 0.02;
  const Lidar lidar(p);
  std::mt19937_64 rng(7);
  const LidarScan scan = lidar.scan(wallAhead(), Eigen::Isometry3d::Identity(), 0.0, rng);
  // Error against the noiseless range 9.5 / (cos e cos a) over the beams that hit the wall.
  double sum = 0.0;
  double sum2 = 0.0;
  int n = 0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 1024; ++j) {
      if (std::isnan(scan.range(i, j))) {
        continue;
      }
      const double err =
          scan.range(i, j) - 9.5 / (std::cos(lidar.elevation(i)) * std::cos(lidar.azimuth(j)));
      sum += err;
      sum2 += err * err;
      ++n;
    }
  }
  ASSERT_GT(n, 20000);
  const double mean = sum / n;
  const double stddev = std::sqrt(sum2 / n - mean * mean);
  // With n > 20000 the sample mean's σ is < 0.02/√20000 = 1.4e-4 and the sample σ's
  // relative spread < 1/√(2n) = 0.5 %: bounds of 4e-4 and 3 % are far outside chance.
  EXPECT_NEAR(mean, 0.0, 4e-4);
  EXPECT_NEAR(stddev, 0.02, 0.02 * 0.03);
}

TEST(Lidar, FoliagePenetrationFollowsItsExponentialDepth) {
  // A spherical canopy r = 1 centred 5 m ahead (entry at 4 m, exit at 6 m) and a wall behind
  // it at 9.5 m. A beam returns from 4 + δ, δ ~ Exp(mean), if δ < 2 m; else it reaches the wall.
  Tree tree;
  tree.trunk = VerticalCylinder{5.0, 0.0, 0.05, -10.0, -9.0};  // out of the way, below
  tree.canopy = Ellipsoid{Eigen::Vector3d(5.0, 0.0, 0.0), Eigen::Vector3d(1.0, 1.0, 1.0)};
  const World world(testing::farGround(), {tree},
                    {NamedBox{"wall", OrientedBox{10.0, 0.0, 0.0, 0.5, 20.0, -20.0, 20.0}}}, {});
  const Ray ray{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  constexpr int kBeams = 5000;
  std::mt19937_64 rng(3);

  // Opaque (mean 0): the canopy surface itself.
  LidarParameters p = noiseless(3, 64);
  EXPECT_NEAR(Lidar(p).castBeam(world, ray, rng)->t, 4.0, 1e-9);

  // Mean 0.3 m: the depth mean truncated at L = 2 m is μ − L·e^(−L/μ)/(1 − e^(−L/μ)) = 0.2975;
  // the standard error over 5000 beams is 0.3/√5000 = 0.0042, so ±0.015 is > 3.5σ.
  p.canopy_penetration_mean = 0.3;
  const Lidar leafy(p);
  double depth_sum = 0.0;
  int foliage = 0;
  for (int k = 0; k < kBeams; ++k) {
    const auto hit = leafy.castBeam(world, ray, rng);
    ASSERT_TRUE(hit);
    if (hit->object.kind == ObjectKind::kCanopy) {
      EXPECT_GE(hit->t, 4.0);
      EXPECT_LT(hit->t, 6.0);
      depth_sum += hit->t - 4.0;
      ++foliage;
    }
  }
  EXPECT_NEAR(depth_sum / foliage, 0.2975, 0.015);

  // Mean 3 m: P(δ > 2) = e^(−2/3) = 0.513 of the beams reach the wall (σ = 0.007).
  p.canopy_penetration_mean = 3.0;
  const Lidar sparse(p);
  int through = 0;
  for (int k = 0; k < kBeams; ++k) {
    const auto hit = sparse.castBeam(world, ray, rng);
    ASSERT_TRUE(hit);
    if (hit->object.kind == ObjectKind::kBox) {
      EXPECT_NEAR(hit->t, 9.5, 1e-9);
      ++through;
    }
  }
  EXPECT_NEAR(static_cast<double>(through) / kBeams, std::exp(-2.0 / 3.0), 0.03);
}

TEST(Lidar, InvalidParametersNameTheField) {
  LidarParameters p;
  p.columns = 8;
  try {
    Lidar{p};
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("columns"), std::string::npos) << e.what();
  }
  p = LidarParameters{};
  p.min_range = 200.0;
  EXPECT_THROW(Lidar{p}, std::invalid_argument);
  p = LidarParameters{};
  p.frame_id.clear();
  EXPECT_THROW(Lidar{p}, std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::sim
