// Following a dense plan with the P2P laws: waypointsAlongArcLength (the controller paper's
// resampling rule on the plan's arc length) and the aim point along the plan (aim_distance).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orchard_nav/controller/plan_waypoints.hpp"
#include "orchard_nav/controller/track_controller.hpp"

namespace orchard_nav::controller {
namespace {

/// A dense straight plan along +x from 0 to `length` every 0.1 m at `speed`, the last at rest.
Mission densePlan(double length, double speed) {
  std::vector<Waypoint> w;
  const int n = static_cast<int>(std::round(length / 0.1));
  for (int i = 0; i <= n; ++i) w.push_back({{length * i / n, 0.0, 0.0}, i == n ? 0.0 : speed});
  return Mission(std::move(w));
}

TEST(PlanWaypoints, TwoMetresAtHalfAMetreKeepsEveryFifthPose) {
  // l = 2.0, s = 0.5: n = ceil(4) - 1 = 3 interior waypoints at 0.5, 1.0, 1.5 m.
  const Mission thin = waypointsAlongArcLength(densePlan(2.0, 0.6), 0.5);
  ASSERT_EQ(thin.size(), 5u);
  const double expected[] = {0.0, 0.5, 1.0, 1.5, 2.0};
  for (std::size_t i = 0; i < thin.size(); ++i) {
    EXPECT_NEAR(thin[i].pose.x, expected[i], 1e-9) << i;
    EXPECT_NEAR(thin[i].pose.y, 0.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(thin[2].speed, 0.6);
  EXPECT_DOUBLE_EQ(thin[4].speed, 0.0) << "the final stop is kept";
}

TEST(PlanWaypoints, UnevenLengthGetsEqualStepsNoLongerThanTheSpacing) {
  // l = 2.1, s = 0.5: n = ceil(4.2) - 1 = 4, steps 2.1 / 5 = 0.42 m.
  const Mission thin = waypointsAlongArcLength(densePlan(2.1, 0.6), 0.5);
  ASSERT_EQ(thin.size(), 6u);
  for (std::size_t i = 1; i < thin.size(); ++i) {
    EXPECT_NEAR(thin[i].pose.x - thin[i - 1].pose.x, 0.42, 1e-9) << i;
  }
}

TEST(PlanWaypoints, APauseInsideThePlanIsKeptAndSplitsTheStretches) {
  std::vector<Waypoint> w;
  for (int i = 0; i <= 30; ++i) {
    const bool pause = i == 10 || i == 30;
    w.push_back({{0.1 * i, 0.0, 0.0}, pause ? 0.0 : 0.5});
  }
  const Mission thin = waypointsAlongArcLength(Mission(std::move(w)), 0.4);
  // [0, 1.0]: n = ceil(2.5) - 1 = 2 (steps 1/3); [1.0, 3.0]: n = 4 (steps 0.4).
  ASSERT_EQ(thin.size(), 1u + 2u + 1u + 4u + 1u);
  EXPECT_NEAR(thin[3].pose.x, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(thin[3].speed, 0.0) << "the pause stays a pause";
  EXPECT_NEAR(thin[1].pose.x, 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(thin[4].pose.x, 1.4, 1e-9);
  for (std::size_t i = 0; i < thin.size(); ++i) {
    if (i != 3 && i + 1 != thin.size()) {
      EXPECT_GT(thin[i].speed, 0.0) << i;
    }
  }
}

TEST(PlanWaypoints, InterpolatesOnTheDenseSegmentAndTakesItsHeading) {
  // An L: 1 m along +x, then 1 m along +y, every 0.25 m; s = 0.6 over l = 2: n = 3, step 0.5.
  std::vector<Waypoint> w;
  for (int i = 0; i <= 4; ++i) w.push_back({{0.25 * i, 0.0, 0.0}, 0.4});
  for (int i = 1; i <= 4; ++i) w.push_back({{1.0, 0.25 * i, M_PI / 2}, i == 4 ? 0.0 : 0.4});
  const Mission thin = waypointsAlongArcLength(Mission(std::move(w)), 0.6);
  ASSERT_EQ(thin.size(), 5u);
  EXPECT_NEAR(thin[1].pose.x, 0.5, 1e-9);
  EXPECT_NEAR(thin[2].pose.x, 1.0, 1e-9);
  EXPECT_NEAR(thin[2].pose.y, 0.0, 1e-9);
  EXPECT_NEAR(thin[3].pose.x, 1.0, 1e-9);
  EXPECT_NEAR(thin[3].pose.y, 0.5, 1e-9);
  EXPECT_NEAR(thin[3].pose.theta, M_PI / 2, 1e-12);
}

TEST(PlanWaypoints, ASpacingLongerThanThePlanKeepsItsEnds) {
  const Mission thin = waypointsAlongArcLength(densePlan(1.0, 0.6), 5.0);
  ASSERT_EQ(thin.size(), 2u);
  EXPECT_NEAR(thin[1].pose.x, 1.0, 1e-12);
}

TEST(PlanWaypoints, TheDrivenWaypointStaysOneOfTheNextPlansOnly) {
  // keep (0.7, 0.05) projects to station 0.7 within 0.15 m: [0, 0.7] gets n = ceil(1.4) - 1 = 1
  // (0.35), [0.7, 2.0] n = ceil(2.6) - 1 = 2 at steps 1.3 / 3.
  const Mission kept = waypointsAlongArcLength(densePlan(2.0, 0.6), 0.5, Vec2{0.7, 0.05}, 0.15);
  const double expected[] = {0.0, 0.35, 0.7, 0.7 + 1.3 / 3, 0.7 + 2.6 / 3, 2.0};
  ASSERT_EQ(kept.size(), 6u);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_NEAR(kept[i].pose.x, expected[i], 1e-9) << i;
    EXPECT_NEAR(kept[i].pose.y, 0.0, 1e-12) << "on the new plan, not at the old point";
  }
  EXPECT_DOUBLE_EQ(kept[2].speed, 0.6);
  // Farther from the plan than the tolerance, or at its end: ignored.
  EXPECT_EQ(waypointsAlongArcLength(densePlan(2.0, 0.6), 0.5, Vec2{0.7, 0.5}, 0.15).size(), 5u);
  EXPECT_EQ(waypointsAlongArcLength(densePlan(2.0, 0.6), 0.5, Vec2{2.5, 0.0}, 0.15).size(), 5u);
}

TEST(PlanWaypoints, RejectsABadSpacing) {
  EXPECT_THROW(waypointsAlongArcLength(densePlan(1.0, 0.6), 0.0), std::invalid_argument);
  EXPECT_THROW(waypointsAlongArcLength(densePlan(1.0, 0.6), std::nan("")), std::invalid_argument);
}

/// A dense plan along the circle of radius `radius` about (0, radius), from the origin heading +x
/// (a left turn of curvature 1 / radius), every 0.1 m of arc over `length`.
Mission denseArc(double radius, double length, double speed) {
  std::vector<Waypoint> w;
  const int n = static_cast<int>(std::round(length / 0.1));
  for (int i = 0; i <= n; ++i) {
    const double a = length * i / n / radius;
    w.push_back({{radius * std::sin(a), radius * (1.0 - std::cos(a)), a}, i == n ? 0.0 : speed});
  }
  return Mission(std::move(w));
}

Command firstCommand(Mode mode, double aim_distance, const Mission& plan, const Pose2D& robot) {
  Parameters p;
  p.mode = mode;
  p.aim_distance = aim_distance;
  p.tangent_blending_radius = 0.0;
  p.lookahead_distance = 0.8;
  TrackController c(p);
  c.setMission(plan, robot, 0.0);
  return c.update(robot, 0.1);
}

TEST(AimDistance, ClippedP2PAimsAtThePlanPointThatFarAhead) {
  // Straight plan along +x, robot at (0.5, 0.1) heading +x, L_a = 0.4. By hand: the goal point
  // is on y = 0 at 0.4 m from the robot, x = 0.5 + sqrt(0.4^2 - 0.1^2) = 0.8873; dtheta =
  // atan2(-0.1, 0.3873) = -0.25268 rad, kappa = dtheta / max(0.4, eps = 0.25) = -0.63170 rad/m
  // (the clip at 10 rad/m does not bind).
  const Pose2D robot{0.5, 0.1, 0.0};
  const Command cmd = firstCommand(Mode::kClippedP2P, 0.4, densePlan(5.0, 0.6), robot);
  EXPECT_NEAR(cmd.heading_error, std::atan2(-0.1, std::sqrt(0.15)), 1e-6);
  EXPECT_NEAR(cmd.kappa, std::atan2(-0.1, std::sqrt(0.15)) / 0.4, 1e-6);
  // The clip at kappa_max = 10 rad/m does not bind: unclipped agrees.
  EXPECT_NEAR(firstCommand(Mode::kUnclippedP2P, 0.4, densePlan(5.0, 0.6), robot).kappa, cmd.kappa,
              1e-12);
}

TEST(AimDistance, OnAnArcTheLawCommandsHalfItsCurvatureAtAnyAimDistance) {
  // On the arc, heading along it: the goal point a chord d ahead lies at dtheta = asin(d / 2R),
  // so P2P commands asin(d / 2R) / d ~ k / 2, while Pure Pursuit's 2 sin(dtheta) / L = 1 / R.
  const double radius = 4.0;  // k = 0.25 rad/m
  const Mission arc = denseArc(radius, 6.0, 0.6);
  const Pose2D robot{0.0, 0.0, 0.0};
  for (double aim : {0.3, 0.4, 0.8}) {
    const Command p2p = firstCommand(Mode::kClippedP2P, aim, arc, robot);
    EXPECT_NEAR(p2p.kappa, std::asin(aim / (2.0 * radius)) / aim, 2e-3) << aim;
    EXPECT_NEAR(p2p.kappa, 0.125, 3e-3) << aim;
  }
  const Command pp = firstCommand(Mode::kPurePursuit, 0.0, arc, robot);
  EXPECT_NEAR(pp.kappa, 0.25, 3e-3);
}

TEST(AimDistance, ProgressIsTheProjectionAndTheLastPoseStops) {
  // Aiming along the plan the robot finishes at the plan's end (the stop), not at each pose.
  Parameters p;
  p.mode = Mode::kClippedP2P;
  p.aim_distance = 0.4;
  TrackController c(p);
  c.setMission(densePlan(1.0, 0.6), {0.0, 0.0, 0.0}, 0.0);
  const Command mid = c.update({0.5, 0.0, 0.0}, 0.1);
  EXPECT_EQ(mid.state, State::kGoto);
  EXPECT_GT(mid.v, 0.0);
  EXPECT_NEAR(mid.kappa, 0.0, 1e-12);
  // finish_abeam (the default): inside reach_radius of the end it holds its heading until the
  // end is abeam, then stops.
  EXPECT_EQ(c.update({0.95, 0.0, 0.0}, 0.2).state, State::kGoto);
  EXPECT_EQ(c.update({1.01, 0.0, 0.0}, 0.3).state, State::kFinished);
  EXPECT_THROW(c.setSteering(Mode::kClippedP2P, 0.8, 0.01), std::invalid_argument);
  EXPECT_EQ(c.parameters().aim_distance, 0.4) << "a bad aim distance changes nothing";
}

}  // namespace
}  // namespace orchard_nav::controller
