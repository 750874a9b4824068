// ObstaclePipeline end to end on ray-cast orchard scans: ground gone, trunks and box kept at
// their true place in odom, with a non-identity robot pose and mounting pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "orchard_nav/perception/obstacle_pipeline.hpp"
#include "synthetic_clouds.hpp"

namespace orchard_nav::perception {
namespace {

using synthetic::kPi;

// World = odom. Ground rises 5 deg along +x with 2 cm noise; two tree rows 4.5 m apart; a
// 0.8 x 0.8 x 0.8 m box on the row centre 7 m ahead of the robot.
struct OrchardFixture {
  synthetic::Scene scene;
  synthetic::Box box;
  Eigen::Isometry3d odom_from_base = Eigen::Isometry3d::Identity();
  Parameters parameters;
  PoseBuffer poses;
  std::int64_t stamp_ns = toNanoseconds(1700000000, 250'000'000);

  OrchardFixture() {
    scene.ground_slope = 5.0 * kPi / 180.0;
    scene.ground_noise = 0.02;
    scene.trunks = synthetic::orchardRows(4.5, 1.5, -6.0, 24.0);
    box.min = Eigen::Vector3d(10.0, -0.4, scene.groundZ(10.0) - 0.1);
    box.max = Eigen::Vector3d(10.8, 0.4, scene.groundZ(10.8) + 0.8);
    scene.boxes.push_back(box);

    // Robot at x = 3 on the slope, heading 20 deg off the slope direction, nose up 5 deg.
    const double yaw = 20.0 * kPi / 180.0;
    const Eigen::Vector3d position(3.0, 0.3, scene.groundZ(3.0));
    odom_from_base.linear() = quaternionFromRpy(0.0, -scene.ground_slope, yaw).toRotationMatrix();
    odom_from_base.translation() = position;

    // Sensor 1.1 m up, 0.2 m forward, yawed 30 deg and pitched 3 deg down on its mount.
    parameters.mounting = MountingPose{0.2, 0.0, 1.1, 0.0, 3.0 * kPi / 180.0, 30.0 * kPi / 180.0};

    // Odometry at 10 ms around the stamp, the robot moving at 0.5 m/s along its heading: the
    // pose at the stamp is exactly odom_from_base (linear motion is interpolated exactly).
    for (int k = -5; k <= 5; ++k) {
      StampedPose p;
      p.stamp_ns = stamp_ns + k * 10'000'000;
      p.position = position + odom_from_base.linear() * Eigen::Vector3d(0.5 * 0.01 * k, 0, 0);
      p.orientation = Eigen::Quaterniond(odom_from_base.linear());
      poses.insert(p);
    }
  }

  Eigen::Isometry3d odomFromSensor() const {
    Eigen::Isometry3d base_from_sensor = Eigen::Isometry3d::Identity();
    const MountingPose& m = parameters.mounting;
    base_from_sensor.linear() = quaternionFromRpy(m.roll, m.pitch, m.yaw).toRotationMatrix();
    base_from_sensor.translation() = Eigen::Vector3d(m.x, m.y, m.z);
    return odom_from_base * base_from_sensor;
  }

  PointCloudData scan(std::vector<Eigen::Vector3f>* sensor_points = nullptr) const {
    synthetic::ScanConfig config;
    config.range_noise = 0.01;
    config.dropout = 0.02;
    config.seed = 7;
    std::vector<Eigen::Vector3f> points = synthetic::castScan(scene, odomFromSensor(), config);
    if (sensor_points != nullptr) {
      *sensor_points = points;
    }
    PointCloudData cloud = synthetic::packOuster(points, 64, 2048);
    cloud.stamp_sec = 1700000000;
    cloud.stamp_nanosec = 250'000'000;
    return cloud;
  }
};

double distanceToBox(const synthetic::Box& box, const Eigen::Vector3d& p) {
  const Eigen::Vector3d clamped = p.cwiseMax(box.min).cwiseMin(box.max);
  return (p - clamped).norm();
}

double distanceToTrunk(const synthetic::Scene& scene, const synthetic::Trunk& t,
                       const Eigen::Vector3d& p) {
  const double radial = std::max(0.0, std::hypot(p.x() - t.x, p.y() - t.y) - t.radius);
  const double base = scene.groundZ(t.x);
  const double vertical = std::max({0.0, base - p.z(), p.z() - (base + t.height)});
  return std::hypot(radial, vertical);
}

TEST(ObstaclePipeline, OrchardScanKeepsTrunksAndBoxAndRemovesGround) {
  OrchardFixture f;
  ObstaclePipeline pipeline(f.parameters);
  const ProcessResult r = pipeline.process(f.scan(), f.poses);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_GT(r.points.size(), 100U);
  EXPECT_EQ(r.stamp_ns, f.stamp_ns);

  // Every output point lies on a trunk or the box (within a voxel, 0.1 m, plus noise), so
  // none is ground and none is misplaced. Being on an object also rules out ground: the
  // lowest 0.15 m of each object is removed together with the ground.
  std::size_t box_points = 0;
  std::vector<std::size_t> trunk_points(f.scene.trunks.size(), 0);
  double box_top = -1e9;
  for (const Point3f& q : r.points) {
    const Eigen::Vector3d p(q.x, q.y, q.z);
    EXPECT_GT(p.z() - f.scene.groundZ(p.x()), 0.1) << p.transpose();
    double nearest = distanceToBox(f.box, p);
    if (nearest < 0.12) {
      ++box_points;
      box_top = std::max(box_top, p.z());
    }
    for (std::size_t i = 0; i < f.scene.trunks.size(); ++i) {
      const double d = distanceToTrunk(f.scene, f.scene.trunks[i], p);
      if (d < 0.12) {
        ++trunk_points[i];
      }
      nearest = std::min(nearest, d);
    }
    EXPECT_LT(nearest, 0.12) << "point on no object: " << p.transpose();
  }

  // The box: its faces towards the sensor are there, up to its top (ground + 0.8 m).
  EXPECT_GE(box_points, 30U);
  EXPECT_NEAR(box_top, f.box.max.z(), 0.12);

  // Every trunk within 9 m of the sensor is seen by many beams: at 9 m the beams are
  // 0.11 m apart vertically and 0.03 m horizontally, so a 2.5 m trunk less its lowest
  // 0.15 m spans about 20 voxel rows of 0.1 m, 2 or more voxels wide on the visible side;
  // the nearer trunks of the row occlude only part of it.
  const Eigen::Vector3d sensor = f.odomFromSensor().translation();
  int near_trunks = 0;
  for (std::size_t i = 0; i < f.scene.trunks.size(); ++i) {
    const synthetic::Trunk& t = f.scene.trunks[i];
    const double range = std::hypot(t.x - sensor.x(), t.y - sensor.y());
    if (range < 9.0) {
      ++near_trunks;
      EXPECT_GE(trunk_points[i], 30U) << "trunk at (" << t.x << ", " << t.y << ")";
    }
  }
  EXPECT_GE(near_trunks, 8);

  const StageCounts& c = r.counts;
  EXPECT_EQ(c.input, 64U * 2048U);
  EXPECT_LE(c.finite, c.input);
  EXPECT_LE(c.cropped, c.finite);
  EXPECT_LE(c.predecimated, c.cropped);
  EXPECT_LT(c.above_ground, c.predecimated / 2);  // most of a scan is ground
  EXPECT_LE(c.voxelized, c.above_ground);
  EXPECT_LE(c.without_isolated, c.voxelized);
  EXPECT_EQ(c.output, r.points.size());
}

TEST(ObstaclePipeline, IsolatedReturnIsDropped) {
  OrchardFixture f;
  std::vector<Eigen::Vector3f> sensor_points;
  PointCloudData cloud = f.scan(&sensor_points);
  // A lone return 1.5 m above the row centre, 5 m ahead, replaces the first hole of the scan.
  const Eigen::Vector3d lone_odom(8.0, 0.3, f.scene.groundZ(8.0) + 1.5);
  const Eigen::Vector3f lone = (f.odomFromSensor().inverse() * lone_odom).cast<float>();
  const auto hole = std::find_if(sensor_points.begin(), sensor_points.end(),
                                 [](const Eigen::Vector3f& p) { return !p.allFinite(); });
  ASSERT_NE(hole, sensor_points.end());
  *hole = lone;
  cloud = synthetic::packOuster(sensor_points, 64, 2048);
  cloud.stamp_sec = 1700000000;
  cloud.stamp_nanosec = 250'000'000;

  const auto countNearLone = [&](const ProcessResult& r) {
    return std::count_if(r.points.begin(), r.points.end(), [&](const Point3f& q) {
      return (Eigen::Vector3d(q.x, q.y, q.z) - lone_odom).norm() < 0.2;
    });
  };
  ObstaclePipeline with_outlier_removal(f.parameters);
  const ProcessResult kept_out = with_outlier_removal.process(cloud, f.poses);
  ASSERT_TRUE(kept_out.ok()) << kept_out.message;
  EXPECT_EQ(countNearLone(kept_out), 0);

  Parameters no_outlier_removal = f.parameters;
  no_outlier_removal.outlier_min_neighbors = 0;
  ObstaclePipeline without(no_outlier_removal);
  const ProcessResult kept_in = without.process(cloud, f.poses);
  ASSERT_TRUE(kept_in.ok()) << kept_in.message;
  EXPECT_EQ(countNearLone(kept_in), 1);
}

TEST(ObstaclePipeline, CloudWithoutPoseIsDropped) {
  OrchardFixture f;
  ObstaclePipeline pipeline(f.parameters);
  PointCloudData cloud = f.scan();
  cloud.stamp_sec += 1;  // 1 s after the newest odometry; tolerance 0.1 s
  const ProcessResult r = pipeline.process(cloud, f.poses);
  EXPECT_EQ(r.error, ProcessError::kNoPose);
  EXPECT_EQ(r.pose_error, PoseLookupError::kOutOfTolerance);
  EXPECT_TRUE(r.points.empty());
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(pipeline.process(f.scan(), PoseBuffer{}).pose_error, PoseLookupError::kEmpty);
}

TEST(ObstaclePipeline, MalformedCloudIsReportedWithItsReason) {
  OrchardFixture f;
  ObstaclePipeline pipeline(f.parameters);
  PointCloudData cloud = f.scan();
  cloud.data.resize(cloud.data.size() / 2);
  const ProcessResult r = pipeline.process(cloud, f.poses);
  EXPECT_EQ(r.error, ProcessError::kMalformedCloud);
  EXPECT_EQ(r.decode_error, DecodeError::kDataSizeMismatch);
  EXPECT_STREQ(toString(r.error), "malformed_cloud");
  EXPECT_TRUE(r.points.empty());
}

TEST(ObstaclePipeline, BorrowedPointBytesAreReadAndValidatedLikeTheCloudsOwn) {
  // A node passes its message's buffer and a header whose data is empty.
  OrchardFixture f;
  ObstaclePipeline owned(f.parameters);
  ObstaclePipeline borrowed(f.parameters);
  const PointCloudData cloud = f.scan();
  PointCloudData header = cloud;
  header.data.clear();
  const ProcessResult a = owned.process(cloud, f.poses);
  const ProcessResult b = borrowed.process(header, pointBytes(cloud), f.poses);
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  ASSERT_GT(a.points.size(), 100U);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].x, b.points[i].x);
    EXPECT_EQ(a.points[i].y, b.points[i].y);
    EXPECT_EQ(a.points[i].z, b.points[i].z);
  }
  // The size checked is that of the borrowed bytes, not of the (empty) header.data.
  const ProcessResult short_bytes =
      borrowed.process(header, PointBytes{cloud.data.data(), cloud.data.size() - 1}, f.poses);
  EXPECT_EQ(short_bytes.decode_error, DecodeError::kDataSizeMismatch);
  EXPECT_TRUE(short_bytes.points.empty());
}

TEST(ObstaclePipeline, CloudInAnotherFrameIsRejectedWhenTheSensorFrameIsSet) {
  OrchardFixture f;
  const PointCloudData cloud = f.scan();  // frame_id "os_lidar"
  f.parameters.sensor_frame = "os_sensor";
  ObstaclePipeline strict(f.parameters);
  const ProcessResult r = strict.process(cloud, f.poses);
  EXPECT_EQ(r.error, ProcessError::kWrongFrame);
  EXPECT_NE(r.message.find("'os_lidar'"), std::string::npos) << r.message;
  f.parameters.sensor_frame = "os_lidar";
  ObstaclePipeline matching(f.parameters);
  EXPECT_TRUE(matching.process(cloud, f.poses).ok());
}

TEST(ObstaclePipeline, EmptyAndAllNanCloudsGiveNoPoints) {
  OrchardFixture f;
  ObstaclePipeline pipeline(f.parameters);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint32_t width : {0U, 2048U}) {
    const std::vector<Eigen::Vector3f> holes(width * 64U, Eigen::Vector3f(nan, nan, nan));
    PointCloudData cloud = synthetic::packOuster(holes, width == 0 ? 0U : 64U, width);
    cloud.stamp_sec = 1700000000;
    cloud.stamp_nanosec = 250'000'000;
    const ProcessResult r = pipeline.process(cloud, f.poses);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(r.points.empty());
    EXPECT_EQ(r.counts.finite, 0U);
  }
}

TEST(ObstaclePipeline, OutputCapSubsamples) {
  OrchardFixture f;
  f.parameters.max_output_points = 50;
  ObstaclePipeline pipeline(f.parameters);
  const ProcessResult r = pipeline.process(f.scan(), f.poses);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LE(r.points.size(), 50U);
  EXPECT_GT(r.points.size(), 25U);  // stride ceil(n / 50) keeps more than half the cap
}

TEST(PackXyzCloud, RoundTripsThroughTheDecoder) {
  const std::vector<Point3f> points = {{1.0F, 2.0F, 3.0F}, {-4.5F, 0.25F, 1e3F}};
  const PointCloudData cloud = packXyzCloud(points, toNanoseconds(12, 345));
  EXPECT_EQ(cloud.frame_id, "odom");
  EXPECT_EQ(cloud.stamp_sec, 12);
  EXPECT_EQ(cloud.stamp_nanosec, 345U);
  EXPECT_EQ(cloud.height, 1U);
  EXPECT_EQ(cloud.width, 2U);
  EXPECT_EQ(cloud.point_step, 12U);
  EXPECT_EQ(cloud.row_step, 24U);
  ASSERT_EQ(cloud.fields.size(), 3U);
  EXPECT_EQ(cloud.fields[2].name, "z");
  EXPECT_EQ(cloud.fields[2].offset, 8U);
  EXPECT_EQ(cloud.fields[2].datatype, PointFieldData::kFloat32);
  const DecodeResult back = decodeXyz(cloud);
  ASSERT_TRUE(back.ok()) << back.message;
  ASSERT_EQ(back.points.size(), 2U);
  EXPECT_EQ(back.points[1].x, -4.5F);
  EXPECT_EQ(back.points[1].z, 1e3F);
  const PointCloudData negative = packXyzCloud({}, -1);  // 1 ns before the epoch
  EXPECT_EQ(negative.stamp_sec, -1);
  EXPECT_EQ(negative.stamp_nanosec, 999'999'999U);
}

void expectInvalid(const Parameters& p, const std::string& field) {
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument for " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(Parameters, DefaultsAreValid) { EXPECT_NO_THROW(Parameters{}.validate()); }

TEST(Parameters, EachBadFieldIsNamed) {
  Parameters p;
  p.voxel_size = 0.0;
  expectInvalid(p, "voxel_size");
  p = Parameters{};
  p.crop.min_x = 30.0;
  expectInvalid(p, "crop.min_x");
  p = Parameters{};
  p.mounting.z = std::nan("");
  expectInvalid(p, "mounting.z");
  p = Parameters{};
  p.mounting.pitch = 2.0;
  expectInvalid(p, "mounting.pitch");
  p = Parameters{};
  p.ground.max_slope = 0.0;
  expectInvalid(p, "ground.max_slope");
  p = Parameters{};
  p.predecimation_size = 0.5;  // > voxel_size
  expectInvalid(p, "predecimation_size");
  p = Parameters{};
  p.outlier_radius = -1.0;
  expectInvalid(p, "outlier_radius");
  p = Parameters{};
  p.outlier_min_neighbors = -1;
  expectInvalid(p, "outlier_min_neighbors");
  p = Parameters{};
  p.pose_tolerance_s = 11.0;
  expectInvalid(p, "pose_tolerance_s");
  p = Parameters{};
  p.max_output_points = 0;
  expectInvalid(p, "max_output_points");
  p = Parameters{};
  p.decode.max_points = 0;
  expectInvalid(p, "max_input_points");
  p = Parameters{};
  p.min_range = -0.1;
  expectInvalid(p, "min_range");
  p = Parameters{};
  p.self_filter.max_z = -5.0;
  expectInvalid(p, "self_filter.min_z");
  EXPECT_THROW(ObstaclePipeline{p}, std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::perception
