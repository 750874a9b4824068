// The tracked vehicle against its equations: lag step response, acceleration and speed
// limits, exact straight and circular motion, slip.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/sim/tracked_vehicle.hpp"

namespace orchard_nav::sim {
namespace {

// No lag, no slip, limits far away: the vehicle is an ideal unicycle.
TrackedVehicleParameters ideal() {
  TrackedVehicleParameters p;
  p.linear_time_constant = 0.0;
  p.angular_time_constant = 0.0;
  p.max_linear_acceleration = 1e6;
  p.max_angular_acceleration = 1e6;
  p.max_linear_speed = 10.0;
  p.max_angular_speed = 10.0;
  p.longitudinal_slip = 0.0;
  p.yaw_slip = 0.0;
  return p;
}

void run(TrackedVehicle* v, const VelocityCommand& cmd, int steps, double dt = 0.01) {
  for (int k = 0; k < steps; ++k) {
    v->step(cmd, dt);
  }
}

TEST(TrackedVehicle, FirstOrderLagReaches63PercentAtTau) {
  // v(t) = v_c·(1 − e^(−t/τ)); at t = τ: 1 − e^(−1) = 0.6321206. The per-step update is the
  // exact discretisation, so 20 steps of 10 ms with τ = 0.2 s land on it.
  TrackedVehicleParameters p = ideal();
  p.linear_time_constant = 0.2;
  p.angular_time_constant = 0.1;
  TrackedVehicle v(p, Pose2D{}, 1);
  run(&v, {1.0, 2.0}, 10);  // t = 0.1 s = τ_ω
  EXPECT_NEAR(v.trackYawRate(), 2.0 * 0.6321206, 1e-6);
  run(&v, {1.0, 2.0}, 10);  // t = 0.2 s = τ_v
  EXPECT_NEAR(v.trackSpeed(), 0.6321206, 1e-6);
  // At t = 3τ: 1 − e^(−3) = 0.9502129.
  run(&v, {1.0, 2.0}, 40);
  EXPECT_NEAR(v.trackSpeed(), 0.9502129, 1e-6);
}

TEST(TrackedVehicle, AccelerationLimitIsRespected) {
  TrackedVehicleParameters p = ideal();
  p.max_linear_acceleration = 0.5;
  p.max_angular_acceleration = 1.0;
  TrackedVehicle v(p, Pose2D{}, 1);
  double previous = 0.0;
  for (int k = 1; k <= 100; ++k) {
    v.step({1.0, 1.0}, 0.01);
    EXPECT_LE(v.trackSpeed() - previous, 0.5 * 0.01 + 1e-12);
    previous = v.trackSpeed();
    if (k == 50) {
      EXPECT_NEAR(v.trackSpeed(), 0.25, 1e-12);   // 0.5 m/s² · 0.5 s
      EXPECT_NEAR(v.trackYawRate(), 0.5, 1e-12);  // 1 rad/s² · 0.5 s
    }
  }
  EXPECT_NEAR(v.trackSpeed(), 0.5, 1e-12);  // 0.5 m/s² · 1 s, still below the 1 m/s command
  // Braking is limited the same way.
  v.step({0.0, 0.0}, 0.1);
  EXPECT_NEAR(v.trackSpeed(), 0.45, 1e-12);
}

TEST(TrackedVehicle, SpeedLimitsClampTheCommand) {
  TrackedVehicleParameters p = ideal();
  p.max_linear_speed = 0.8;
  p.max_reverse_speed = 0.3;
  p.max_angular_speed = 0.5;
  TrackedVehicle v(p, Pose2D{}, 1);
  v.step({5.0, -5.0}, 0.01);
  EXPECT_DOUBLE_EQ(v.trackSpeed(), 0.8);
  EXPECT_DOUBLE_EQ(v.trackYawRate(), -0.5);
  v.step({-5.0, 0.0}, 0.01);
  EXPECT_DOUBLE_EQ(v.trackSpeed(), -0.3);
}

TEST(TrackedVehicle, StraightLine) {
  // 0.5 m/s for 10 s at heading 30° from (1, 2): (1 + 5 cos 30°, 2 + 5 sin 30°).
  TrackedVehicle v(ideal(), Pose2D{1.0, 2.0, M_PI / 6}, 1);
  run(&v, {0.5, 0.0}, 1000);
  EXPECT_NEAR(v.pose().x, 1.0 + 5.0 * std::cos(M_PI / 6), 1e-9);
  EXPECT_NEAR(v.pose().y, 2.0 + 5.0 * std::sin(M_PI / 6), 1e-9);
  EXPECT_NEAR(v.pose().theta, M_PI / 6, 1e-12);
}

TEST(TrackedVehicle, ConstantCurvatureCircle) {
  // v = 0.5, ω = 0.25: radius R = v/ω = 2 about (0, 2) from the origin heading +x. After
  // t = 4 s, θ = 1 rad, x = R sin θ, y = R(1 − cos θ), and every pose stays on the circle.
  TrackedVehicle v(ideal(), Pose2D{}, 1);
  for (int k = 0; k < 400; ++k) {
    v.step({0.5, 0.25}, 0.01);
    EXPECT_NEAR(std::hypot(v.pose().x, v.pose().y - 2.0), 2.0, 1e-9);
  }
  EXPECT_NEAR(v.pose().theta, 1.0, 1e-12);
  EXPECT_NEAR(v.pose().x, 2.0 * std::sin(1.0), 1e-9);
  EXPECT_NEAR(v.pose().y, 2.0 * (1.0 - std::cos(1.0)), 1e-9);
  EXPECT_NEAR(v.twist().vx, 0.5, 1e-12);
  EXPECT_NEAR(v.twist().wz, 0.25, 1e-12);
}

TEST(TrackedVehicle, SlipReducesSpeedAndYawRate) {
  TrackedVehicleParameters p = ideal();
  p.longitudinal_slip = 0.1;
  p.yaw_slip = 0.2;
  TrackedVehicle straight(p, Pose2D{}, 1);
  run(&straight, {1.0, 0.0}, 1000);  // 10 s at (1 − 0.1)·1 m/s = 9 m
  EXPECT_NEAR(straight.pose().x, 9.0, 1e-9);
  TrackedVehicle turning(p, Pose2D{}, 1);
  run(&turning, {0.0, 0.5}, 100);  // 1 s at (1 − 0.2)·0.5 rad/s = 0.4 rad
  EXPECT_NEAR(turning.pose().theta, 0.4, 1e-12);
}

TEST(TrackedVehicle, LateralSkidIsOutwardsInATurn) {
  TrackedVehicleParameters p = ideal();
  p.lateral_slip_gain = 0.1;
  TrackedVehicle v(p, Pose2D{}, 1);
  v.step({1.0, 0.5}, 0.01);
  // v_y = −k·v_x·ω = −0.1·1·0.5: to the right of a left turn.
  EXPECT_NEAR(v.twist().vy, -0.05, 1e-12);
}

TEST(TrackedVehicle, SlipNoiseIsSeededAndChangesTheMotion) {
  TrackedVehicleParameters p = ideal();
  p.longitudinal_slip = 0.1;
  p.slip_noise_stddev = 0.05;
  TrackedVehicle a(p, Pose2D{}, 42);
  TrackedVehicle b(p, Pose2D{}, 42);
  TrackedVehicle c(p, Pose2D{}, 43);
  run(&a, {1.0, 0.2}, 500);
  run(&b, {1.0, 0.2}, 500);
  run(&c, {1.0, 0.2}, 500);
  EXPECT_EQ(a.pose().x, b.pose().x);
  EXPECT_EQ(a.pose().y, b.pose().y);
  EXPECT_NE(a.pose().x, c.pose().x);
}

TEST(TrackedVehicle, BadInputsAreRejectedOrIgnored) {
  TrackedVehicle v(ideal(), Pose2D{}, 1);
  EXPECT_THROW(v.step({1.0, 0.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(v.step({1.0, 0.0}, std::nan("")), std::invalid_argument);
  v.step({std::nan(""), std::numeric_limits<double>::infinity()}, 0.01);
  EXPECT_EQ(v.trackSpeed(), 0.0);
  EXPECT_EQ(v.trackYawRate(), 0.0);
  TrackedVehicleParameters p;
  p.yaw_slip = 1.5;
  try {
    TrackedVehicle bad(p, Pose2D{}, 1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("yaw_slip"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TrackedVehicle(ideal(), Pose2D{std::nan(""), 0.0, 0.0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::sim
