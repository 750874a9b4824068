// The Simulator: determinism for a seed, scan and localisation timing, noise statistics,
// terrain-following sensor pose, and collision latching.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/sim/simulator.hpp"
#include "sim_test_worlds.hpp"

namespace orchard_nav::sim {
namespace {

SimulatorParameters smallLidar() {
  SimulatorParameters p;
  p.lidar.beams = 16;
  p.lidar.columns = 256;
  return p;
}

World orchard() { return World(testing::orchardDescription(2), 3); }

// Drives a gentle arc for `seconds`, taking every scan and measurement.
struct Trace {
  std::vector<LocalisationMeasurement> measurements;
  std::vector<LidarScan> scans;
};
Trace drive(Simulator* sim, double seconds) {
  Trace trace;
  const int steps = static_cast<int>(std::lround(seconds / 0.01));
  for (int k = 0; k < steps; ++k) {
    sim->step({0.6, 0.05}, 0.01);
    if (auto m = sim->takeMeasurement()) {
      trace.measurements.push_back(*m);
    }
    if (auto s = sim->scan()) {
      trace.scans.push_back(std::move(*s));
    }
  }
  return trace;
}

TEST(Simulator, SameSeedSameRunDifferentSeedDifferentNoise) {
  SimulatorParameters p = smallLidar();
  p.vehicle.slip_noise_stddev = 0.02;
  Simulator a(orchard(), p, 5);
  Simulator b(orchard(), p, 5);
  Simulator c(orchard(), p, 6);
  const Trace ta = drive(&a, 1.0);
  const Trace tb = drive(&b, 1.0);
  const Trace tc = drive(&c, 1.0);
  ASSERT_EQ(ta.measurements.size(), tb.measurements.size());
  ASSERT_EQ(ta.scans.size(), tb.scans.size());
  for (std::size_t i = 0; i < ta.measurements.size(); ++i) {
    EXPECT_EQ(ta.measurements[i].pose.x, tb.measurements[i].pose.x);
    EXPECT_EQ(ta.measurements[i].pose.theta, tb.measurements[i].pose.theta);
  }
  for (std::size_t i = 0; i < ta.scans.size(); ++i) {
    EXPECT_EQ(ta.scans[i].cloud.data, tb.scans[i].cloud.data);
    EXPECT_NE(ta.scans[i].cloud.data, tc.scans[i].cloud.data);
  }
  EXPECT_EQ(a.truePose().x, b.truePose().x);
  EXPECT_NE(a.truePose().x, c.truePose().x);  // slip noise differs
  EXPECT_NE(ta.measurements.back().pose.y, tc.measurements.back().pose.y);
}

TEST(Simulator, ScansAndMeasurementsComeAtTheirRates) {
  SimulatorParameters p = smallLidar();
  p.localisation_rate = 20.0;
  Simulator sim(orchard(), p, 1);
  // The t = 0 samples come first.
  ASSERT_TRUE(sim.scan());
  ASSERT_TRUE(sim.takeMeasurement());
  EXPECT_FALSE(sim.scan());
  EXPECT_FALSE(sim.takeMeasurement());
  const Trace t = drive(&sim, 1.0);
  // 10 Hz over (0, 1] s: t = 0.1 … 1.0; 20 Hz: t = 0.05 … 1.0.
  ASSERT_EQ(t.scans.size(), 10u);
  ASSERT_EQ(t.measurements.size(), 20u);
  for (std::size_t i = 0; i < t.scans.size(); ++i) {
    const double stamp = t.scans[i].cloud.stamp_sec + 1e-9 * t.scans[i].cloud.stamp_nanosec;
    EXPECT_NEAR(stamp, 0.1 * (i + 1), 1e-6);
  }
  EXPECT_NEAR(t.measurements.back().stamp, 1.0, 1e-9);
  EXPECT_NEAR(sim.time(), 1.0, 1e-9);
  // One long step: several scans fall due, the latest is kept and the others counted.
  sim.step({0.0, 0.0}, 0.35);
  ASSERT_TRUE(sim.scan());
  EXPECT_EQ(sim.droppedScans(), 2u);
}

TEST(Simulator, MotionDistortedScansAreStampedAtTheSweepStart) {
  SimulatorParameters p = smallLidar();
  p.lidar.motion_distortion = true;
  Simulator sim(orchard(), p, 1);
  EXPECT_FALSE(sim.scan());  // the first sweep has only begun
  const Trace t = drive(&sim, 1.0);
  // Sweeps [0, 0.1], …, [0.9, 1.0]: ten scans stamped 0.0 … 0.9.
  ASSERT_EQ(t.scans.size(), 10u);
  for (std::size_t i = 0; i < t.scans.size(); ++i) {
    const double stamp = t.scans[i].cloud.stamp_sec + 1e-9 * t.scans[i].cloud.stamp_nanosec;
    EXPECT_NEAR(stamp, 0.1 * i, 1e-6);
  }
}

TEST(Simulator, LocalisationNoiseHasTheConfiguredSpread) {
  SimulatorParameters p;
  p.lidar_enabled = false;
  p.localisation.position_stddev = 0.02;
  p.localisation.yaw_stddev = 0.005;
  p.localisation_rate = 100.0;
  Simulator sim(testing::sceneWith({}, {}), p, 9);
  double sx = 0.0, sx2 = 0.0, sth2 = 0.0;
  int n = 0;
  for (int k = 0; k < 4000; ++k) {
    sim.step({0.5, 0.1}, 0.01);
    const auto m = sim.takeMeasurement();
    ASSERT_TRUE(m);
    const double ex = m->pose.x - sim.truePose().x;
    sx += ex;
    sx2 += ex * ex;
    sth2 += std::pow(wrapAngle(m->pose.theta - sim.truePose().theta), 2);
    ++n;
  }
  // n = 4000: the sample σ is within 3.4 % of σ at 3 standard errors (1/√(2n) = 1.1 %).
  EXPECT_NEAR(std::sqrt(sx2 / n), 0.02, 0.02 * 0.05);
  EXPECT_NEAR(sx / n, 0.0, 0.02 * 4.0 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sth2 / n), 0.005, 0.005 * 0.05);
}

TEST(Simulator, SensorPoseFollowsMountAndTerrain) {
  SimulatorParameters p = smallLidar();
  p.initial_x = 2.0;
  p.lidar.mount_x = 0.3;
  p.lidar.mount_z = 0.9;
  // Flat ground: the sensor is at (2.3, 0, 0.9).
  p.follow_terrain = true;
  WorldDescription flat;
  flat.rows.count = 0;
  flat.ground.amplitude = 0.0;
  flat.ground.slope_x = 0.0;
  const Simulator on_flat(World(flat, 1), p, 1);
  EXPECT_TRUE(on_flat.trueSensorPose().translation().isApprox(Eigen::Vector3d(2.3, 0.0, 0.9)));
  // On a 10 % climb along x, base_link is at z = 0.2 and its x axis is (1, 0, 0.1)/√1.01:
  // the nose points up, i.e. pitch = −atan 0.1 in ROS convention.
  WorldDescription slope = flat;
  slope.ground.slope_x = 0.1;
  const Simulator on_slope(World(slope, 1), p, 1);
  const Eigen::Isometry3d base = on_slope.trueBasePose3d();
  EXPECT_NEAR(base.translation().z(), 0.2, 1e-12);
  EXPECT_TRUE(base.linear().col(0).isApprox(Eigen::Vector3d(1.0, 0.0, 0.1).normalized()));
  EXPECT_NEAR(base.linear().determinant(), 1.0, 1e-12);
  const Eigen::Vector3d expected_sensor =
      base.translation() + base.linear() * Eigen::Vector3d(0.3, 0.0, 0.9);
  EXPECT_TRUE(on_slope.trueSensorPose().translation().isApprox(expected_sensor));
}

TEST(Simulator, CollisionIsLatchedAndClearanceTracked) {
  // A box whose near face is at x = 3; the 1.2 m vehicle (front at +0.6) starts at 0 and drives
  // into it at 1 m/s. Its clearance starts at 3 − 0.6 = 2.4.
  SimulatorParameters p;
  p.lidar_enabled = false;
  p.vehicle.linear_time_constant = 0.0;
  p.vehicle.max_linear_acceleration = 100.0;
  p.vehicle.longitudinal_slip = 0.0;
  const World world = testing::sceneWith({OrientedBox{3.5, 0.0, 0.0, 0.5, 0.5, -1.0, 1.0}}, {});
  Simulator sim(world, p, 1);
  EXPECT_NEAR(sim.clearance().distance, 2.4, 1e-12);
  EXPECT_FALSE(sim.firstCollision());
  for (int k = 0; k < 300; ++k) {
    sim.step({1.0, 0.0}, 0.01);
  }
  ASSERT_TRUE(sim.firstCollision());
  // Contact when x = 2.4: after 2.4 s (one step of acceleration costs nothing with 100 m/s²).
  EXPECT_NEAR(sim.firstCollision()->time, 2.4, 0.011);
  EXPECT_EQ(sim.firstCollision()->object, (ObjectRef{ObjectKind::kBox, 0}));
  EXPECT_TRUE(sim.collision().colliding);
  EXPECT_LT(sim.minimumClearanceSoFar().distance, 0.0);
}

TEST(Simulator, RejectsBadParametersAndSteps) {
  SimulatorParameters p;
  p.vehicle.max_linear_speed = -1.0;
  try {
    Simulator sim(testing::sceneWith({}, {}), p, 1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.max_linear_speed"), std::string::npos)
        << e.what();
  }
  Simulator sim(testing::sceneWith({}, {}), smallLidar(), 1);
  EXPECT_THROW(sim.step({}, -0.1), std::invalid_argument);
  EXPECT_THROW(sim.step({}, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::sim
