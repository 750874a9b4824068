// The steps of one replan (replan_steps.hpp), each alone on hand-built inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/planner/reference_trajectory.hpp"
#include "orchard_nav/planner/replan_steps.hpp"
#include "orchard_nav/planner/trajectory_output.hpp"

namespace orchard_nav::planner::replan {
namespace {

ObstacleIndex indexOf(std::vector<Eigen::Vector2d> points) {
  ObstacleIndex index;
  index.build(std::move(points));
  return index;
}

/// A straight B-spline along +x from x0 at `speed` (control points equally spaced).
UniformBSpline straightCurve(double x0, double speed, int n, const Parameters& params) {
  Eigen::Matrix2Xd q(2, n);
  for (int i = 0; i < n; ++i) q.col(i) = Eigen::Vector2d(x0 + speed * params.knot_interval * i, 0);
  return UniformBSpline(q, params.spline_degree, params.knot_interval);
}

TEST(ReplanSteps, CheckStartSeparatesFreeEscapingAndInCollision) {
  const Parameters params;
  const double d_safe = params.safeDistance(), r = params.circumscribedRadius();
  const StartCheck free = checkStart(indexOf({{d_safe + 0.5, 0.0}}), params, 0.03);
  EXPECT_FALSE(free.escaping);
  EXPECT_FALSE(free.in_collision);
  EXPECT_DOUBLE_EQ(free.clearance, d_safe);
  const double between = 0.5 * (r + d_safe);
  const StartCheck escaping = checkStart(indexOf({{0.0, between}}), params, 0.03);
  EXPECT_TRUE(escaping.escaping);
  EXPECT_FALSE(escaping.in_collision);
  EXPECT_NEAR(escaping.clearance, between - 0.03, 1e-12);
  const StartCheck touching = checkStart(indexOf({{r, 0.0}}), params, 0.03);
  EXPECT_TRUE(touching.in_collision);
  EXPECT_NE(touching.reason.find("circumscribed radius"), std::string::npos);
}

TEST(ReplanSteps, StartStateTakesThePreviousSpeedAndSteersToThePathSpeed) {
  const Parameters params;
  const ObstacleIndex none;
  // Measured 0.5 m/s, path 1.5 m/s, no previous plan: v = 0.5 along the heading (+y), and the
  // tangential acceleration is capped at a_max / 2.
  const BoundaryState cold = startState(M_PI / 2, 0.5, 1.5, std::nullopt, false, none, params);
  EXPECT_NEAR(cold.velocity.x(), 0.0, 1e-12);
  EXPECT_NEAR(cold.velocity.y(), 0.5, 1e-12);
  EXPECT_NEAR(cold.acceleration.y(), 0.5 * params.max_acceleration, 1e-12);
  // Following a previous plan at 0.8 m/s: its speed, not the measured one.
  const UniformBSpline previous = straightCurve(-1.0, 0.8, 12, params);
  const BoundaryState hot =
      startState(0.0, 0.5, 0.8, PreviousAtNow{&previous, 2.0}, false, none, params);
  EXPECT_NEAR(hot.velocity.x(), 0.8, 1e-9);
  EXPECT_NEAR(hot.acceleration.norm(), 0.0, 1e-9);
}

/// A curve turning left (y grows with x^2), 0.4 m per knot interval.
UniformBSpline turningCurve(const Parameters& params) {
  Eigen::Matrix2Xd q(2, 12);
  for (int i = 0; i < 12; ++i) q.col(i) = Eigen::Vector2d(0.4 * i, 0.02 * i * i);
  return UniformBSpline(q, params.spline_degree, params.knot_interval);
}

TEST(ReplanSteps, ClosestTimeFindsWhereARobotOffThePlansTimingIsOnIt) {
  const Parameters params;
  const UniformBSpline straight = straightCurve(-1.0, 0.8, 12, params);
  // 0.1 m beside x = 0.5, guessed 0.4 s off: the closest point is the one at x = 0.5.
  const Eigen::Vector2d robot(0.5, 0.1);
  const double guess = 0.4 + 1.5 / 0.8;
  const double t = closestTime(straight, robot, guess, 2.0);
  EXPECT_NEAR(straight.value(t).x(), 0.5, 1e-4);
  EXPECT_NEAR((straight.value(t) - robot).norm(), 0.1, 1e-4);
  // The search stays within the window around the guess: its nearer end.
  const double near_end = closestTime(straight, robot, guess + 1.0, 0.5);
  EXPECT_NEAR(near_end, guess + 0.5, 1e-9);
  // On a turning curve the answer is a local minimum of the distance: the curve's tangent there
  // is perpendicular to the offset.
  const UniformBSpline turning = turningCurve(params);
  const Eigen::Vector2d off = turning.value(1.3) + Eigen::Vector2d(-0.05, 0.08);
  const double t_turn = closestTime(turning, off, 1.0, 2.0);
  EXPECT_NEAR((turning.value(t_turn) - off).dot(turning.derivative(t_turn, 1).normalized()), 0.0,
              2e-4);
}

TEST(ReplanSteps, StartOnPreviousPlanIsThePlansStateWithinTheToleranceOnly) {
  Parameters params;
  const UniformBSpline turning = turningCurve(params);
  const double at = 1.2;
  const Eigen::Vector2d tangent = turning.derivative(at, 1).normalized();
  const Eigen::Vector2d normal(-tangent.y(), tangent.x());
  // The robot (the cycle's origin) 0.15 m beside the plan, within the 0.2 m default: the start
  // is the plan's point (0.15 m from the origin), its velocity and its acceleration.
  const Eigen::Vector2d origin = turning.value(at) + 0.15 * normal;
  const std::optional<BoundaryState> start =
      startOnPreviousPlan(PreviousAtNow{&turning, at}, origin, false, params);
  ASSERT_TRUE(start.has_value());
  EXPECT_NEAR((start->position - (turning.value(at) - origin)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(start->position.norm(), 0.15, 1e-12);
  EXPECT_NEAR((start->velocity - turning.derivative(at, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((start->acceleration - turning.derivative(at, 2)).norm(), 0.0, 1e-12);
  EXPECT_GT(start->acceleration.dot(normal), 0.0);  // it keeps the plan's left turn
  // Beyond the tolerance, escaping, or the paper's form: the plan starts at the robot.
  const Eigen::Vector2d far = turning.value(at) + 0.25 * normal;
  EXPECT_FALSE(startOnPreviousPlan(PreviousAtNow{&turning, at}, far, false, params));
  EXPECT_FALSE(startOnPreviousPlan(PreviousAtNow{&turning, at}, origin, true, params));
  params.plan_start_max_deviation = 0.3;
  EXPECT_TRUE(startOnPreviousPlan(PreviousAtNow{&turning, at}, far, false, params));
  params.start_on_previous_plan = false;
  EXPECT_FALSE(startOnPreviousPlan(PreviousAtNow{&turning, at}, origin, false, params));
  // A previous plan at rest there: the robot's heading decides how the curve leaves.
  params.start_on_previous_plan = true;
  const UniformBSpline resting = straightCurve(0.0, 0.0, 12, params);
  EXPECT_FALSE(
      startOnPreviousPlan(PreviousAtNow{&resting, 1.0}, Eigen::Vector2d::Zero(), false, params));
}

TEST(ReplanSteps, StartStateFromRestEscapingBendsAwayFromTheObstacle) {
  const Parameters params;
  const ObstacleIndex ahead = indexOf({{0.65, 0.05}});  // ahead, a little to the left
  const BoundaryState plain = startState(0.0, 0.0, 0.6, std::nullopt, false, ahead, params);
  EXPECT_NEAR(plain.acceleration.x(), 0.5 * params.max_acceleration, 1e-12);
  EXPECT_NEAR(plain.acceleration.y(), 0.0, 1e-12);
  const BoundaryState escaping = startState(0.0, 0.0, 0.6, std::nullopt, true, ahead, params);
  const Eigen::Vector2d away = distanceGradient(ahead, Eigen::Vector2d::Zero());
  EXPECT_LT(away.x(), 0.0);
  EXPECT_GT(escaping.acceleration.dot(away), 0.0) << "not bent away from the obstacle";
  EXPECT_LT(escaping.acceleration.y(), 0.0) << "should turn right, away from the left obstacle";
}

TEST(ReplanSteps, DistanceGradientPointsAwayFromTheNearestPoint) {
  const ObstacleIndex one = indexOf({{1.0, 0.0}});
  const Eigen::Vector2d g = distanceGradient(one, {0.0, 0.0});
  EXPECT_NEAR(g.x(), -1.0, 1e-6);
  EXPECT_NEAR(g.y(), 0.0, 1e-6);
}

TEST(ReplanSteps, FrontEndOnReferenceForcesTheFirstSegmentsOnlyWhenEscaping) {
  const Parameters params;
  FrontEnd front_end(params.safeDistance(), params.astar_resolution, params.clearance_margin);
  const ObstacleIndex none = indexOf({});
  front_end.setObstacles(&none.points(), {-5.0, -5.0}, {10.0, 5.0});
  front_end.beginCycle();
  const Eigen::Matrix2Xd q = straightCurve(0.0, 0.6, 12, params).controlPoints();
  EXPECT_TRUE(frontEndOnReference(front_end, q, 3, none, false).anchors.empty());
  const FrontEndResult escaping = frontEndOnReference(front_end, q, 3, none, true);
  ASSERT_TRUE(escaping.feasible) << escaping.reason;
  std::vector<int> indices;
  for (const auto& a : escaping.anchors) indices.push_back(a.index);
  EXPECT_EQ(indices, (std::vector<int>{3, 4, 5, 6, 7, 8}));  // p .. 3p - 1
}

TEST(ReplanSteps, GuidePathReplacesEachCollidingRunByItsAStarPath) {
  Eigen::Matrix2Xd q(2, 6);
  for (int i = 0; i < 6; ++i) q.col(i) = Eigen::Vector2d(i, 0.0);
  FrontEndResult fe;
  fe.runs = {{1, 4}};
  fe.guide_paths = {{{1.0, 0.0}, {2.5, 1.0}, {4.0, 0.0}}};
  const std::vector<Eigen::Vector2d> guide = guidePath(q, fe, {10.0, 20.0});
  const std::vector<Eigen::Vector2d> expected{
      {10.0, 20.0}, {11.0, 20.0}, {12.5, 21.0}, {14.0, 20.0}, {15.0, 20.0}};
  ASSERT_EQ(guide.size(), expected.size());
  for (std::size_t k = 0; k < guide.size(); ++k) EXPECT_TRUE(guide[k].isApprox(expected[k]));
}

TEST(ReplanSteps, InitialGuessIsTheShiftedPreviousOrTheAnchoredReference) {
  Eigen::Matrix2Xd q = Eigen::Matrix2Xd::Zero(2, 5);
  const std::vector<CollisionAnchor> anchors{{2, {1.0, 2.0}}};
  const Eigen::Matrix2Xd cold = initialGuess(q, anchors, std::nullopt);
  EXPECT_TRUE(cold.col(2).isApprox(Eigen::Vector2d(1.0, 2.0)));
  EXPECT_TRUE(cold.col(1).isZero());
  const Eigen::Matrix2Xd shifted = Eigen::Matrix2Xd::Constant(2, 5, 7.0);
  EXPECT_TRUE(initialGuess(q, anchors, shifted).isApprox(shifted));
}

TEST(ReplanSteps, PushAnchorsAwayMovesOnlyTheSupportOfTheHitSegmentByTheLack) {
  const Parameters params;
  const UniformBSpline curve = straightCurve(0.0, 1.0, 12, params);
  // An obstacle 0.5 m to the right of the curve at t = 2 s (segment 4 with Delta t = 0.5 s).
  const Eigen::Vector2d at = curve.value(2.0);
  const ObstacleIndex obstacle = indexOf({at + Eigen::Vector2d(0.0, -0.5)});
  std::vector<CollisionAnchor> anchors{{2, {1.0, 0.0}}, {5, {2.5, 0.0}}, {9, {4.5, 0.0}}};
  const int segment = pushAnchorsAway(anchors, curve, 2.0, obstacle, params);
  EXPECT_EQ(segment, 4);
  const double lack = params.safeDistance() + params.clearance_margin - 0.5;
  EXPECT_NEAR(anchors[1].anchor.y(), lack, 1e-6);  // index 5 in 4 .. 7: pushed left
  EXPECT_NEAR(anchors[1].anchor.x(), 2.5, 1e-6);
  EXPECT_DOUBLE_EQ(anchors[0].anchor.y(), 0.0);  // index 2: untouched
  EXPECT_DOUBLE_EQ(anchors[2].anchor.y(), 0.0);  // index 9: untouched
  EXPECT_EQ(segmentSupport(10, 3, 3),
            (std::vector<bool>{false, false, false, true, true, true, true, false, false, false}));
}

TEST(ReplanSteps, PaperFormRetryLeavesTheAnchorsWhereTheGuidingPathPutThem) {
  Parameters params;
  params.retry_push_anchors = false;
  const UniformBSpline curve = straightCurve(0.0, 1.0, 12, params);
  const ObstacleIndex obstacle = indexOf({curve.value(2.0) + Eigen::Vector2d(0.0, -0.5)});
  std::vector<CollisionAnchor> anchors{{5, {2.5, 0.0}}};
  EXPECT_EQ(pushAnchorsAway(anchors, curve, 2.0, obstacle, params), 4);
  EXPECT_DOUBLE_EQ(anchors[0].anchor.x(), 2.5);
  EXPECT_DOUBLE_EQ(anchors[0].anchor.y(), 0.0);
}

TEST(ReplanSteps, PaperFormStartStateIsTheMeasuredSpeedWithoutAcceleration) {
  Parameters params;
  params.start_from_previous_plan = false;
  params.start_speed_recovery = false;
  const ObstacleIndex none;
  // A previous plan turning left at 0.8 m/s: ignored; the measured 0.5 m/s along the heading.
  Eigen::Matrix2Xd q(2, 12);
  for (int i = 0; i < 12; ++i) q.col(i) = Eigen::Vector2d(0.4 * i, 0.02 * i * i);
  const UniformBSpline turning(q, params.spline_degree, params.knot_interval);
  const BoundaryState start =
      startState(0.0, 0.5, 1.5, PreviousAtNow{&turning, 2.0}, false, none, params);
  EXPECT_NEAR(start.velocity.x(), 0.5, 1e-12);
  EXPECT_NEAR(start.velocity.y(), 0.0, 1e-12);
  EXPECT_NEAR(start.acceleration.norm(), 0.0, 1e-12);
  // Each extension alone: the previous plan's normal acceleration, or the speed recovery.
  params.start_from_previous_plan = true;
  const BoundaryState continued =
      startState(0.0, 0.5, 1.5, PreviousAtNow{&turning, 2.0}, false, none, params);
  EXPECT_GT(continued.acceleration.y(), 0.0);
  EXPECT_NEAR(continued.acceleration.x(), 0.0, 1e-12);
  params.start_from_previous_plan = false;
  params.start_speed_recovery = true;
  const BoundaryState recovering = startState(0.0, 0.5, 1.5, std::nullopt, false, none, params);
  EXPECT_NEAR(recovering.acceleration.x(), 0.5 * params.max_acceleration, 1e-12);
}

TEST(ReplanSteps, RejoinBlendStartsPhiZeroAtTheRobotAndThePaperFormOnThePath) {
  // The robot 0.5 m left of a straight path: with 3 per metre of offset the blend runs over
  // max(1, 3 * 0.5) = 1.5 m with weight (1 + cos(pi s / 1.5)) / 2 on the offset, 0.75 at 0.5 m.
  PathWindow window;
  for (int i = 0; i <= 16; ++i) {
    window.points.emplace_back(0.5 * i, 0.0);
    window.speeds.push_back(0.6);
    window.arc_length.push_back(0.5 * i);
  }
  window.remaining_length = 20.0;
  BoundaryState start;
  start.position = {0.0, 0.5};
  start.velocity = {0.6, 0.0};
  auto free = [](const Eigen::Vector2d&) { return true; };
  Parameters params;
  params.rejoin_length_per_offset = 3.0;
  const auto blended = buildReference(window, start, params, free);
  ASSERT_TRUE(blended.has_value());
  ASSERT_GT(blended->targets.size(), 6u);  // samples every 0.1 m
  EXPECT_NEAR(blended->targets[0].position.y(), 0.5, 1e-9);
  EXPECT_NEAR(blended->targets[5].position.y(), 0.375, 1e-9);
  EXPECT_NEAR(blended->targets[20].position.y(), 0.0, 1e-12);
  // 1.5 per metre of offset: max(1, 0.75) = 1 m, weight 0.5 at s = 0.5 m, 0 from s = 1 m on.
  params.rejoin_length_per_offset = 1.5;
  const auto shorter = buildReference(window, start, params, free);
  ASSERT_TRUE(shorter.has_value());
  EXPECT_NEAR(shorter->targets[5].position.y(), 0.25, 1e-9);
  EXPECT_NEAR(shorter->targets[10].position.y(), 0.0, 1e-12);
  params.rejoin_blend = false;
  const auto paper = buildReference(window, start, params, free);
  ASSERT_TRUE(paper.has_value());
  EXPECT_NEAR(paper->targets[0].position.y(), 0.0, 1e-12);
  EXPECT_NEAR(paper->targets[5].position.y(), 0.0, 1e-12);
}

TEST(ReplanSteps, BrakeBeforeCollisionStopsShortOfAFarCollisionOnly) {
  std::vector<TrajectorySample> samples;
  for (int k = 0; k <= 100; ++k) samples.push_back({0.1 * k, 0.0, 0.0, 10.0 + 0.1 * k, 1.0});
  // Collision at t = 5 s (s = 5 m): rest 0.3 m before it, 4.7 m ahead.
  const auto braking = brakeBeforeCollision(samples, 10.0, 5.0, 1.0, 1.0);
  ASSERT_TRUE(braking.has_value());
  EXPECT_NEAR(braking->stop_distance, 4.7, 0.11);
  EXPECT_NEAR(braking->samples.back().x, braking->stop_distance, 1e-6);
  EXPECT_DOUBLE_EQ(braking->samples.back().v, 0.0);
  // At 0.5 m ahead: closer than 1 m/s needs to brake (0.5 m) + 0.3 m: stop now.
  EXPECT_FALSE(brakeBeforeCollision(samples, 10.0, 0.5, 1.0, 1.0).has_value());
}

}  // namespace
}  // namespace orchard_nav::planner::replan
