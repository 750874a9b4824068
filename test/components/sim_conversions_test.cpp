// Core ⇄ message conversions of the sim node, without DDS (time, planar poses and point clouds
// are tested with message_conversions in message_conversions_test.cpp). Expected values are
// worked out by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "message_conversions.hpp"
#include "sim_conversions.hpp"

namespace orchard_nav::components::sim_conversions {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SimConversions, TiltedPoseKeepsItsHeading) {
  // Rz(0.8) · Ry(0.05) · Rx(-0.03): ZYX yaw of this rotation is 0.8 by construction.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d(4.0, 1.0, 0.12));
  pose.rotate(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) *
              Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitX()));
  const geometry_msgs::msg::Pose msg = toPoseMessage(pose);
  EXPECT_DOUBLE_EQ(msg.position().z(), 0.12);
  const auto& q = msg.orientation();
  EXPECT_NEAR(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w(), 1.0, 1e-12);
  EXPECT_NEAR(msg_conv::toPose2D(msg).theta, 0.8, 1e-12);
}

TEST(SimConversions, OdometryCarriesFramesStampTwistAndCovariances) {
  sim::LocalisationParameters localisation;
  localisation.position_stddev = 0.03;          // white
  localisation.position_bias_stddev = 0.04;     // bias: σ² = 0.03² + 0.04² = 0.0025
  localisation.yaw_stddev = 0.005;              // σ² = 2.5e-5
  localisation.linear_velocity_stddev = 0.1;    // σ² = 0.01
  localisation.angular_velocity_stddev = 0.02;  // σ² = 4e-4
  const OdometryNoise noise = odometryNoise(localisation);
  const auto odom = toOdometry(msg_conv::toPoseMessage(Pose2D{1.0, 2.0, 0.5}),
                               sim::BodyTwist{0.4, -0.01, 0.2}, noise, 7.5, "odom", "base_link");
  EXPECT_EQ(odom.header().frame_id(), "odom");
  EXPECT_EQ(odom.child_frame_id(), "base_link");
  EXPECT_EQ(odom.header().stamp().sec(), 7);
  EXPECT_EQ(odom.header().stamp().nanosec(), 500000000u);
  EXPECT_DOUBLE_EQ(odom.pose().pose().position().x(), 1.0);
  EXPECT_DOUBLE_EQ(odom.twist().twist().linear().x(), 0.4);
  EXPECT_DOUBLE_EQ(odom.twist().twist().linear().y(), -0.01);
  EXPECT_DOUBLE_EQ(odom.twist().twist().angular().z(), 0.2);
  const auto& pc = odom.pose().covariance();
  const auto& tc = odom.twist().covariance();
  for (std::size_t r = 0; r < 6; ++r) {
    for (std::size_t c = 0; c < 6; ++c) {
      if (r != c) {
        EXPECT_EQ(pc[r * 6 + c], 0.0);
        EXPECT_EQ(tc[r * 6 + c], 0.0);
      }
    }
  }
  EXPECT_NEAR(pc[0], 0.0025, 1e-15);
  EXPECT_NEAR(pc[7], 0.0025, 1e-15);
  EXPECT_NEAR(pc[35], 2.5e-5, 1e-18);
  EXPECT_NEAR(tc[0], 0.01, 1e-15);
  EXPECT_NEAR(tc[35], 4e-4, 1e-17);
  for (const std::size_t i : {14u, 21u, 28u}) {  // z, roll, pitch; vz, wx, wy
    EXPECT_EQ(pc[i], kUnmeasuredVariance);
    EXPECT_EQ(tc[i], kUnmeasuredVariance);
  }
  OdometryNoise exact;
  exact.unmeasured_variance = 0.0;
  const auto truth = toOdometry(msg_conv::toPoseMessage(Pose2D{}), sim::BodyTwist{}, exact, 0.0,
                                "odom", "base_link");
  for (const double v : truth.pose().covariance()) EXPECT_EQ(v, 0.0);
}

TEST(SimConversions, TransformIsOdomToBaseLink) {
  const auto tf = toTransformMessage(Pose2D{3.0, -1.0, -kPi / 2}, 2.0, "odom", "base_link");
  ASSERT_EQ(tf.transforms().size(), 1u);
  const auto& t = tf.transforms()[0];
  EXPECT_EQ(t.header().frame_id(), "odom");
  EXPECT_EQ(t.child_frame_id(), "base_link");
  EXPECT_EQ(t.header().stamp().sec(), 2);
  EXPECT_DOUBLE_EQ(t.transform().translation().x(), 3.0);
  EXPECT_DOUBLE_EQ(t.transform().translation().y(), -1.0);
  // yaw −π/2: q = (0, 0, −√2/2, √2/2).
  EXPECT_NEAR(t.transform().rotation().z(), -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(t.transform().rotation().w(), std::sqrt(0.5), 1e-15);
}

TEST(SimConversions, ClockCarriesTheSimTime) {
  // 7.5 s = 7 s + 500,000,000 ns.
  const auto clock = toClockMessage(7.5);
  EXPECT_EQ(clock.clock().sec(), 7);
  EXPECT_EQ(clock.clock().nanosec(), 500000000u);
  EXPECT_THROW(toClockMessage(-1.0), std::invalid_argument);
}

TEST(SimConversions, VelocityCommandRejectsAnyNonFiniteComponent) {
  geometry_msgs::msg::Twist twist;
  twist.linear().x(0.5);
  twist.linear().y(0.3);  // ignored: a tracked chassis cannot strafe
  twist.angular().z(-0.2);
  const auto command = toVelocityCommand(twist);
  ASSERT_TRUE(command);
  EXPECT_DOUBLE_EQ(command->linear, 0.5);
  EXPECT_DOUBLE_EQ(command->angular, -0.2);

  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (const double b : bad) {
    for (int component = 0; component < 6; ++component) {
      geometry_msgs::msg::Twist t = twist;
      switch (component) {
        case 0:
          t.linear().x(b);
          break;
        case 1:
          t.linear().y(b);
          break;
        case 2:
          t.linear().z(b);
          break;
        case 3:
          t.angular().x(b);
          break;
        case 4:
          t.angular().y(b);
          break;
        default:
          t.angular().z(b);
          break;
      }
      EXPECT_FALSE(toVelocityCommand(t)) << "component " << component << " = " << b;
    }
  }
}

}  // namespace
}  // namespace orchard_nav::components::sim_conversions
