// Trajectory resampling, polyline projection, curvature and footprint clearance.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/evaluation/clearance.hpp"
#include "orchard_nav/evaluation/path_errors.hpp"
#include "orchard_nav/evaluation/polyline.hpp"
#include "synthetic_trajectories.hpp"

namespace orchard_nav::evaluation {
namespace {

TEST(Polyline, SignedLateralDeviationIsPositiveToTheLeft) {
  const Polyline east({{0, 0}, {10, 0}});
  EXPECT_DOUBLE_EQ(east.project(3, 0.3).lateral, 0.3);
  EXPECT_DOUBLE_EQ(east.project(3, -0.3).lateral, -0.3);
  EXPECT_DOUBLE_EQ(east.project(3, 0.3).station, 3.0);
  const Polyline west({{10, 0}, {0, 0}});
  EXPECT_DOUBLE_EQ(west.project(3, 0.3).lateral, -0.3);  // y > 0 is on the right going west
  EXPECT_DOUBLE_EQ(west.project(3, 0.3).station, 7.0);
  EXPECT_NEAR(west.project(3, 0.3).heading, M_PI, 1e-12);
}

TEST(Polyline, CornersAndEndsUseTheNearestPoint) {
  // An L: (0,0) -> (4,0) -> (4,4). The point (5, 2) is 1 m right of the second leg (going +y,
  // the right is +x), station 4 + 2 = 6. Past the start, (-3, 4) is 5 m from vertex (0,0).
  const Polyline l({{0, 0}, {4, 0}, {4, 0}, {4, 4}});  // duplicate vertex dropped
  EXPECT_EQ(l.vertices().size(), 3u);
  EXPECT_DOUBLE_EQ(l.length(), 8.0);
  const auto p = l.project(5, 2);
  EXPECT_DOUBLE_EQ(p.lateral, -1.0);
  EXPECT_DOUBLE_EQ(p.station, 6.0);
  EXPECT_EQ(p.segment, 1u);
  EXPECT_DOUBLE_EQ(std::abs(l.project(-3, 4).lateral), 5.0);
}

TEST(Polyline, RejectsDegenerateInput) {
  EXPECT_THROW(Polyline({{1, 1}}), std::invalid_argument);
  EXPECT_THROW(Polyline({{1, 1}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(Polyline({{0, 0}, {NAN, 1}}), std::invalid_argument);
}

TEST(Trajectory, ResampleAtPaperPeriodInterpolatesLinearly) {
  // Samples every 0.03 s of x = t, θ crossing ±π: at t = 0.2 s, x = 0.2 exactly (linear).
  Trajectory tr;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.03 * k;
    tr.push_back({t, t, 0.0, k < 50 ? 3.1 : -3.1, 1.0, 0.0});
  }
  const auto r = resampleUniform(tr);
  // Span 3.0 s -> samples at 0, 0.2, ..., 3.0: 16 of them.
  ASSERT_EQ(r.size(), 16u);
  EXPECT_NEAR(r[1].t, 0.2, 1e-12);
  EXPECT_NEAR(r[1].x, 0.2, 1e-12);
  EXPECT_NEAR(r[15].t, 3.0, 1e-12);
  // Between θ = 3.1 (t = 1.47) and θ = -3.1 (t = 1.50) the heading goes the short way through
  // π; at t = 1.485 it is ±π, never 0.
  EXPECT_NEAR(std::abs(interpolateAt(tr, 1.485).theta), M_PI, 1e-9);
  EXPECT_THROW(resampleUniform(tr, 0.0), std::invalid_argument);
  Trajectory backwards = tr;
  backwards[5].t = backwards[4].t;
  EXPECT_THROW(resampleUniform(backwards), std::invalid_argument);
}

TEST(Trajectory, ArcLengthOfAStraightRun) {
  // x = 0.6 t for 10 s: 6 m; between 2.5 s and 7.5 s: 3 m.
  const auto tr = test::graphTrajectory(
      0.6, 10.0, 0.1, [](double) { return 0.0; }, [](double) { return 0.0; });
  EXPECT_NEAR(arcLength(tr), 6.0, 1e-9);
  EXPECT_NEAR(arcLengthBetween(tr, 2.5, 7.5), 3.0, 1e-9);
}

TEST(Curvature, CircleOfKnownRadius) {
  // R = 2 m, v = 0.5 m/s: κ = 1/R = 0.5 rad/m, both from ω/v and from any three points.
  const auto tr = test::circleTrajectory(2.0, 0.5, 20.0, 0.01);
  EXPECT_DOUBLE_EQ(twistCurvature(tr[10], 0.05), 0.5);
  const auto k = geometricCurvature(resampleUniform(tr), 0.02);
  EXPECT_TRUE(std::isnan(k.front()));
  EXPECT_TRUE(std::isnan(k.back()));
  for (std::size_t i = 1; i + 1 < k.size(); ++i) EXPECT_NEAR(k[i], 0.5, 1e-9) << i;
}

TEST(Curvature, GuardsAgainstLowSpeedAndShortChords) {
  // v = 0.01 m/s with ω = 0.1 rad/s would read 10 rad/m: below the 0.05 m/s guard -> NaN.
  EXPECT_TRUE(std::isnan(twistCurvature({0, 0, 0, 0, 0.01, 0.1}, 0.05)));
  EXPECT_DOUBLE_EQ(twistCurvature({0, 0, 0, 0, -0.5, 0.25}, 0.05), -0.5);
  // Chords of 1 cm under a 2 cm guard -> NaN; a right turn is negative:
  // (0,0) (1,0) (1,-1): right angle, circumradius √2/2, κ = -√2.
  EXPECT_TRUE(std::isnan(mengerCurvature({0, 0}, {0.01, 0}, {0.02, 0.01}, 0.02)));
  EXPECT_NEAR(mengerCurvature({0, 0}, {1, 0}, {1, -1}, 0.02), -std::sqrt(2.0), 1e-12);
}

TEST(Clearance, RectangleToCircle) {
  // Footprint 1.0 x 0.6 at the origin. Circle r = 0.5 at (2, 0): 2 - 0.5 - 0.5 = 1.0.
  // Yawed 90°: the half-width 0.3 faces +x: 2 - 0.3 - 0.5 = 1.2. At (2, 2) with yaw 0, the
  // nearest point is the corner (0.5, 0.3): hypot(1.5, 1.7) - 0.5.
  const Footprint fp{1.0, 0.6, 0.0};
  EXPECT_NEAR(distance(fp.at({0, 0, 0}), Circle{2, 0, 0.5}), 1.0, 1e-12);
  EXPECT_NEAR(distance(fp.at({0, 0, M_PI / 2}), Circle{2, 0, 0.5}), 1.2, 1e-12);
  EXPECT_NEAR(distance(fp.at({0, 0, 0}), Circle{2, 2, 0.5}), std::hypot(1.5, 1.7) - 0.5, 1e-12);
  EXPECT_EQ(distance(fp.at({0, 0, 0}), Circle{0.6, 0, 0.2}), 0.0);  // overlapping
  // forward_offset 0.4 moves the rectangle 0.4 m ahead: 2 - 0.4 - 0.5 - 0.5 = 0.6.
  EXPECT_NEAR(distance(Footprint{1.0, 0.6, 0.4}.at({0, 0, 0}), Circle{2, 0, 0.5}), 0.6, 1e-12);
}

TEST(Clearance, RectangleToRectangle) {
  const Footprint fp{1.0, 0.6, 0.0};
  const auto robot = fp.at({0, 0, 0});
  // Unit box at (3, 0): 3 - 0.5 - 0.5 = 2.0.
  EXPECT_NEAR(distance(robot, OrientedBox{3, 0, 0, 1, 1}), 2.0, 1e-12);
  // Rotated 45°: its vertex points at the robot from 3 - √2/2: gap 3 - √2/2 - 0.5.
  EXPECT_NEAR(distance(robot, OrientedBox{3, 0, M_PI / 4, 1, 1}), 2.5 - std::sqrt(0.5), 1e-12);
  // Corner to corner: robot corner (0.5, 0.3), box corner (1.5, 1.5).
  EXPECT_NEAR(distance(robot, OrientedBox{2, 2, 0, 1, 1}), std::hypot(1.0, 1.2), 1e-12);
  EXPECT_EQ(distance(robot, OrientedBox{0.9, 0.1, 0.3, 1, 1}), 0.0);
}

TEST(Clearance, MinimumAlongATrajectoryNamesTheObstacle) {
  // Driving along y = 0 past a circle r = 0.2 at (5, 1.0) and a trunk r = 0.1 at (8, -0.6):
  // the circle's gap is 1.0 - 0.3 - 0.2 = 0.5, the trunk's 0.6 - 0.3 - 0.1 = 0.2 at x = 8.
  const auto tr = test::graphTrajectory(
      1.0, 10.0, 0.01, [](double) { return 0.0; }, [](double) { return 0.0; });
  Obstacles obs;
  obs.circles.push_back({5, 1.0, 0.2});
  obs.trunks.push_back({8, -0.6, 0.1});
  const auto r = minimumClearance(tr, Footprint{1.0, 0.6, 0.0}, obs);
  EXPECT_NEAR(r.min_clearance, 0.2, 1e-9);
  EXPECT_EQ(r.nearest, "trunk 0");
  EXPECT_FALSE(r.collision);
  // The robot's front reaches within 0.2 m from x = 7.5 on; first such sample: t = 7.5.
  EXPECT_NEAR(r.time, 7.5, 0.011);
  obs.boxes.push_back({9, 0.2, 0, 0.5, 0.5});
  EXPECT_TRUE(minimumClearance(tr, Footprint{1.0, 0.6, 0.0}, obs).collision);
  obs.circles.push_back({0, 0, -1});
  EXPECT_THROW(minimumClearance(tr, Footprint{1.0, 0.6, 0.0}, obs), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::evaluation
