// The equations of the curvature-constrained controller paper, each against values derived by hand
// in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "orchard_nav/controller/control_law.hpp"
#include "orchard_nav/controller/parameters.hpp"

namespace orchard_nav::controller {
namespace {

TEST(ControlLaw, DistanceIsEuclidean) {
  // (0,0) -> (3,4): the 3-4-5 triangle.
  EXPECT_DOUBLE_EQ(distanceTo({0.0, 0.0, 1.0}, 3.0, 4.0), 5.0);
}

TEST(ControlLaw, HeadingErrorPointsLeftPositive) {
  // Robot at origin facing +x, point at (1, 1): theta_d = 45 deg = pi/4, dtheta = pi/4.
  EXPECT_NEAR(headingError({0.0, 0.0, 0.0}, 1.0, 1.0), M_PI / 4.0, 1e-12);
  // Point at (1, -1): dtheta = -pi/4 (to the right).
  EXPECT_NEAR(headingError({0.0, 0.0, 0.0}, 1.0, -1.0), -M_PI / 4.0, 1e-12);
}

TEST(ControlLaw, HeadingErrorWrapsAcrossPi) {
  // Facing theta = 170 deg, point straight down -x slightly below: theta_d = -170 deg.
  // Raw difference -340 deg, wrapped: +20 deg (a small left turn, not a 340 deg right one).
  const double deg = M_PI / 180.0;
  const Pose2D robot{0.0, 0.0, 170.0 * deg};
  const double x = std::cos(-170.0 * deg);
  const double y = std::sin(-170.0 * deg);
  EXPECT_NEAR(headingError(robot, x, y), 20.0 * deg, 1e-12);
  // Mirror: facing -170 deg, point at +170 deg: -20 deg.
  EXPECT_NEAR(headingError({0.0, 0.0, -170.0 * deg}, std::cos(170.0 * deg), std::sin(170.0 * deg)),
              -20.0 * deg, 1e-12);
}

TEST(ControlLaw, HeadingErrorStaysWithinPi) {
  // Point straight behind: |dtheta| = pi exactly (atan2 gives +pi or -pi, magnitude pi).
  EXPECT_NEAR(std::abs(headingError({0.0, 0.0, 0.0}, -1.0, 0.0)), M_PI, 1e-12);
  // Headings many turns away wrap the same: theta = 0.3 + 4 pi behaves as 0.3.
  EXPECT_NEAR(headingError({0.0, 0.0, 0.3 + 4.0 * M_PI}, 1.0, 0.0), -0.3, 1e-12);
}

TEST(ControlLaw, P2PCurvatureDividesByDistanceBeyondEpsilon) {
  // dtheta = 0.5 rad, d = 2 m > eps = 0.25 m: kappa = 0.5 / 2 = 0.25 rad/m.
  EXPECT_DOUBLE_EQ(p2pCurvature(0.5, 2.0, 0.25), 0.25);
}

TEST(ControlLaw, P2PCurvatureUsesEpsilonAtShortDistance) {
  // d = 0.1 m < eps = 0.25 m: kappa = 0.5 / 0.25 = 2 rad/m (not 0.5 / 0.1 = 5).
  EXPECT_DOUBLE_EQ(p2pCurvature(0.5, 0.1, 0.25), 2.0);
  // d = 0 (on the waypoint): still finite, -1 / 0.25 = -4.
  EXPECT_DOUBLE_EQ(p2pCurvature(-1.0, 0.0, 0.25), -4.0);
}

TEST(ControlLaw, ClipSaturatesBothSigns) {
  // kappa_max = 10: 12 -> 10, -12 -> -10, 3 unchanged, boundary 10 unchanged.
  EXPECT_DOUBLE_EQ(clipCurvature(12.0, 10.0), 10.0);
  EXPECT_DOUBLE_EQ(clipCurvature(-12.0, 10.0), -10.0);
  EXPECT_DOUBLE_EQ(clipCurvature(3.0, 10.0), 3.0);
  EXPECT_DOUBLE_EQ(clipCurvature(10.0, 10.0), 10.0);
}

TEST(ControlLaw, ClippedLawAtTheWorstCase) {
  // Point straight behind at 0.1 m: dtheta = pi, max(d, eps) = 0.25, kappa = 4 pi = 12.57
  // rad/m, above kappa_max = 10, clipped to 10.
  const double kappa = p2pCurvature(M_PI, 0.1, 0.25);
  EXPECT_NEAR(kappa, 4.0 * M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(clipCurvature(kappa, 10.0), 10.0);
}

TEST(ControlLaw, PurePursuitTextbookGeometry) {
  // Lookahead point at (1, 1) from the robot at the origin facing +x: L = sqrt(2),
  // alpha = pi/4, kappa = 2 sin(pi/4) / sqrt(2) = 2 (sqrt(2)/2) / sqrt(2) = 1 rad/m: the circle
  // of radius 1 centred at (0, 1) is tangent to +x at the origin and passes through (1, 1).
  EXPECT_NEAR(purePursuitCurvature(M_PI / 4.0, std::sqrt(2.0)), 1.0, 1e-12);
  // Equivalent form kappa = 2 y / L^2 (Coulter 1992): lateral offset 0.3 at L = 1.5 ->
  // alpha = asin(0.3 / 1.5), kappa = 2 * 0.3 / 2.25 = 0.2667.
  EXPECT_NEAR(purePursuitCurvature(std::asin(0.2), 1.5), 0.6 / 2.25, 1e-12);
}

TEST(ControlLaw, RobotFrameRotation) {
  // Robot at (1, 1) facing +y (pi/2); world point (1, 3) is 2 m straight ahead;
  // world point (0, 1) is 1 m to the left.
  const Pose2D robot{1.0, 1.0, M_PI / 2.0};
  const RobotFramePoint ahead = toRobotFrame(robot, 1.0, 3.0);
  EXPECT_NEAR(ahead.dx, 2.0, 1e-12);
  EXPECT_NEAR(ahead.dy, 0.0, 1e-12);
  const RobotFramePoint left = toRobotFrame(robot, 0.0, 1.0);
  EXPECT_NEAR(left.dx, 0.0, 1e-12);
  EXPECT_NEAR(left.dy, 1.0, 1e-12);
}

TEST(ControlLaw, RequiredTurningRadius) {
  // dx = 1, dy = 1: R = (1 + 1) / 2 = 1 (quarter circle of radius 1).
  EXPECT_DOUBLE_EQ(requiredTurningRadius({1.0, 1.0}), 1.0);
  // dx = 0.3, dy = 0.1: R = (0.09 + 0.01) / 0.2 = 0.5.
  EXPECT_NEAR(requiredTurningRadius({0.3, -0.1}), 0.5, 1e-12);
  // Straight ahead: infinite radius.
  EXPECT_TRUE(std::isinf(requiredTurningRadius({2.0, 0.0})));
}

TEST(Parameters, DefaultsAreTable1) {
  const Parameters p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.control_rate_hz, 10.0);
  EXPECT_DOUBLE_EQ(p.v_nom, 0.6);
  EXPECT_DOUBLE_EQ(p.v_align, 0.25);
  EXPECT_DOUBLE_EQ(p.v_min, 0.15);
  EXPECT_DOUBLE_EQ(p.reach_radius, 0.15);
  EXPECT_DOUBLE_EQ(p.heading_tolerance, 0.4);
  EXPECT_DOUBLE_EQ(p.distance_regularizer, 0.25);
  EXPECT_DOUBLE_EQ(p.min_turning_radius, 0.10);
  EXPECT_DOUBLE_EQ(p.maxCurvature(), 10.0);  // 1 / 0.1
  EXPECT_DOUBLE_EQ(p.tangent_blending_radius, 0.8);
  EXPECT_EQ(p.mode, Mode::kClippedP2P);
  EXPECT_DOUBLE_EQ(p.resample_spacing, 0.0);
}

// Expects validate() to throw a message naming `field`.
void expectRejected(const Parameters& p, const std::string& field) {
  try {
    p.validate();
    FAIL() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(Parameters, ValidateNamesTheField) {
  Parameters p;
  p.v_min = 0.7;  // above v_nom
  expectRejected(p, "v_min");
  p = {};
  p.min_turning_radius = 0.0;
  expectRejected(p, "min_turning_radius");
  p = {};
  p.distance_regularizer = std::nan("");
  expectRejected(p, "distance_regularizer");
  p = {};
  p.heading_tolerance = M_PI;
  expectRejected(p, "heading_tolerance");
  p = {};
  p.resample_spacing = 0.001;
  expectRejected(p, "resample_spacing");
  p = {};
  p.resample_spacing = -1.0;
  expectRejected(p, "resample_spacing");
  p = {};
  p.lookahead_distance = 0.0;
  expectRejected(p, "lookahead_distance");
  p = {};
  p.pause_duration = -1.0;
  expectRejected(p, "pause_duration");
  p = {};
  p.v_nom = 2.0;  // above max_speed 1.0
  expectRejected(p, "v_nom");
}

TEST(Parameters, ModeSpellings) {
  EXPECT_EQ(modeFromString("clipped_p2p"), Mode::kClippedP2P);
  EXPECT_EQ(modeFromString("unclipped_p2p"), Mode::kUnclippedP2P);
  EXPECT_EQ(modeFromString("pure_pursuit"), Mode::kPurePursuit);
  EXPECT_EQ(toString(Mode::kPurePursuit), "pure_pursuit");
  EXPECT_THROW(modeFromString("PurePursuit"), std::invalid_argument);
}

TEST(ControlLaw, ArcCurvatureIsTheInverseOfTheRequiredRadius) {
  // (dx, dy) = (1, 1): R = 2 / 2 = 1 (eq. 12), kappa = 2 * 1 / 2 = 1; to the right it is -1.
  EXPECT_DOUBLE_EQ(arcCurvature({1.0, 1.0}, 0.25), 1.0);
  EXPECT_DOUBLE_EQ(arcCurvature({1.0, -1.0}, 0.25), -1.0);
  EXPECT_DOUBLE_EQ(arcCurvature({0.0, 2.0}, 0.25), 1.0);  // straight left: half a circle, R = 1
  EXPECT_EQ(arcCurvature({3.0, 0.0}, 0.25), 0.0);
  // Inside eps the gain stops growing as in eq. 9: (0, 0.1) gives 2 * 0.1 / (0.1 * 0.25) = 8,
  // not 1 / R = 20.
  EXPECT_DOUBLE_EQ(arcCurvature({0.0, 0.1}, 0.25), 8.0);
}

TEST(ControlLaw, InsideTightestTurnMeasuresFromTheTurnCentre) {
  // R = 0.5: the left turn circles (0, 0.5), the right one (0, -0.5).
  EXPECT_NEAR(insideTightestTurn({0.0, 0.5}, 0.5), 0.5, 1e-12);  // the centre itself
  EXPECT_NEAR(insideTightestTurn({0.1, 0.3}, 0.5), 0.5 - std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(insideTightestTurn({0.0, -1.0}, 0.5), 0.0, 1e-12);   // on the circle
  EXPECT_NEAR(insideTightestTurn({0.0, -2.0}, 0.5), -1.0, 1e-12);  // outside: reachable
  EXPECT_LT(insideTightestTurn({2.0, 0.0}, 0.5), 0.0);             // ahead
}

}  // namespace
}  // namespace orchard_nav::controller
