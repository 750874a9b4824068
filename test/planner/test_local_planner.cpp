// LocalPlanner on orchard scenes: open row, Smooth-Planner's avoidance scene (single cycle and
// closed loop), blocked row, hot start, curvature extension, invalid input.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/planner/cost_terms.hpp"
#include "orchard_nav/planner/local_planner.hpp"
#include "scenes.hpp"

namespace orchard_nav::planner {
namespace {

/// Brute-force minimum planar distance from p to the cloud (independent of the k-d tree).
double clearance(const Eigen::Vector2d& p, const std::vector<Eigen::Vector3f>& cloud) {
  double best = INFINITY;
  for (const auto& o : cloud) best = std::min(best, (o.head<2>().cast<double>() - p).norm());
  return best;
}

/// The default parameters with a solve-time budget (max_solve_time, wall time) no cycle reaches:
/// on a loaded machine preemption alone can use up 20 ms and cut a cycle's retries short. The
/// tests that need retries (detours, escapes) judge the plans; the benchmark measures the time.
Parameters unboundedSolveTime() {
  Parameters params;
  params.max_solve_time = 10.0;
  return params;
}

TEST(LocalPlanner, OpenRowPlanStaysOnTheTaskPath) {
  LocalPlanner planner{Parameters{}};
  const auto scene = scenes::openRow();
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 1.0, 0.0, 0.0, 0.6, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_GT(r.samples.size(), 50u);
  for (const auto& s : r.samples) EXPECT_LT(std::abs(s.y), 0.02) << "at x = " << s.x;
  // 8 m horizon.
  EXPECT_NEAR(r.samples.back().x - r.samples.front().x, 8.0, 0.05);
  EXPECT_EQ(r.stats.colliding_points, 0);
}

TEST(LocalPlanner, AvoidanceScenePlanIsClearTangentAndWithinLimits) {
  Parameters params = unboundedSolveTime();
  LocalPlanner planner{params};
  const auto scene = scenes::rowWithObstacle(6.0);
  const double theta = 0.0;
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 1.0, 0.0, theta, 0.6, 10.0));
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_TRUE(r.trajectory.has_value());
  EXPECT_GT(r.stats.colliding_points, 0);
  const UniformBSpline& traj = *r.trajectory;
  const double d_safe = params.safeDistance();
  double max_lateral = 0.0;
  for (double t = 0.0; t <= traj.duration(); t += 0.005) {  // <= 5 mm apart at <= 1 m/s
    const Eigen::Vector2d p = traj.value(t);
    ASSERT_GE(clearance(p, scene.cloud), d_safe) << "t = " << t;
    // Soft limit: documented tolerance 5 % over v_max.
    EXPECT_LE(traj.derivative(t, 1).norm(), params.max_speed * 1.05) << "t = " << t;
    max_lateral = std::max(max_lateral, std::abs(p.y()));
  }
  for (const auto& s : r.samples) EXPECT_LE(s.v, params.max_speed * 1.05);
  // It went around the obstacle: lateral offset of at least obstacle radius + d_safe.
  EXPECT_GT(max_lateral, scenes::kObstacleRadius + d_safe);
  // Leaves tangent to the heading at the current speed, samples stamped from request.time.
  const Eigen::Vector2d v0 = traj.derivative(0.0, 1);
  EXPECT_NEAR(v0.x(), 0.6, 1e-9);
  EXPECT_NEAR(v0.y(), 0.0, 1e-9);
  EXPECT_NEAR(r.samples.front().theta, theta, 1e-9);
  EXPECT_DOUBLE_EQ(r.samples.front().t, 10.0);
  // Ends back on the task path (y = 0) at the horizon.
  EXPECT_NEAR(r.samples.back().y, 0.0, 1e-6);
  EXPECT_FALSE(r.guide_path.empty());
}

TEST(LocalPlanner, ClosedLoopAvoidanceKeepsClearanceAndReturnsToThePath) {
  // Perfect tracking at 10 Hz: each cycle the robot moves along the plan for 0.1 s.
  Parameters params = unboundedSolveTime();
  LocalPlanner planner{params};
  const auto scene = scenes::rowWithObstacle(6.0);
  Pose2D pose{0.0, 0.0, 0.0};
  double speed = 0.6;
  double time = 0.0;
  double max_lateral = 0.0;
  double final_lateral = INFINITY;
  int side = 0;
  int hot = 0;
  while (pose.x < 14.0 && time < 60.0) {
    PlanningRequest req = scenes::makeRequest(scene, pose.x, pose.y, pose.theta, speed, time);
    const PlanningResult r = planner.plan(req);
    ASSERT_TRUE(r.ok()) << "at x = " << pose.x << ": " << r.reason;
    hot += r.stats.hot_started ? 1 : 0;
    const Eigen::Vector2d p = r.trajectory->value(0.1);
    const Eigen::Vector2d v = r.trajectory->derivative(0.1, 1);
    pose = {p.x(), p.y(), std::atan2(v.y(), v.x())};
    speed = v.norm();
    time += 0.1;
    ASSERT_GE(clearance(p, scene.cloud), params.safeDistance()) << "x = " << p.x();
    max_lateral = std::max(max_lateral, std::abs(p.y()));
    // One side only: once the detour has begun it never swaps sides before the obstacle.
    if (side == 0 && std::abs(p.y()) > 0.2) side = p.y() > 0.0 ? 1 : -1;
    if (side != 0 && p.x() < scene.obstacle_centre.x()) {
      EXPECT_GT(side * p.y(), 0.0) << "swapped sides at x = " << p.x();
    }
    // Back on the task path (J_path extension) a few metres after the obstacle.
    if (p.x() > 11.5) {
      EXPECT_LT(std::abs(p.y()), 0.1) << "not back on the path at x = " << p.x();
    }
    final_lateral = std::abs(p.y());
  }
  EXPECT_LT(final_lateral, 0.05);
  EXPECT_GT(max_lateral, scenes::kObstacleRadius + params.safeDistance());
  // Inside the row: at least d_safe from the tree lines.
  EXPECT_LT(max_lateral, scenes::kRowHalfWidth - scenes::kTrunkRadius - params.safeDistance());
  EXPECT_GT(hot, 100);  // every cycle after the first should hot start
}

TEST(LocalPlanner, ClosedLoopPassesABoxBesideATrunkWithTheRealSafeDistance) {
  // The ci_smoke scenario in the planner alone: the robot approaches a 1.0 m wide box from 3 m
  // before it at 0.6 m/s and is moved along each plan for 0.1 s (10 Hz, perfect tracking).
  // Every cycle must give a plan (a failed cycle is a stopping plan: the robot would stall
  // before the box) whose curve keeps d_safe, and the robot must get past the box.
  Parameters params = unboundedSolveTime();
  LocalPlanner planner{params};
  const auto scene = scenes::rowWithBox(5.0);
  const double d_safe = params.safeDistance();  // 0.725 m
  Pose2D pose{2.0, 0.0, 0.0};
  double speed = 0.6;
  double time = 0.0;
  double max_lateral = 0.0;
  double max_lateral_at_trunks = 0.0;  // within 0.1 m of x = 5.0, level with the trunks
  while (pose.x < 9.0 && time < 30.0) {
    const PlanningResult r =
        planner.plan(scenes::makeRequest(scene, pose.x, pose.y, pose.theta, speed, time));
    ASSERT_TRUE(r.ok()) << "at x = " << pose.x << ", y = " << pose.y << ": " << r.reason;
    const UniformBSpline& traj = *r.trajectory;
    // Every plan, not only the executed part, every 0.02 s (<= 2 cm apart at <= 1 m/s).
    for (double t = 0.0; t <= traj.duration(); t += 0.02) {
      ASSERT_GE(clearance(traj.value(t), scene.cloud), d_safe) << "plan at x = " << pose.x;
    }
    const Eigen::Vector2d p = traj.value(0.1);
    const Eigen::Vector2d v = traj.derivative(0.1, 1);
    pose = {p.x(), p.y(), std::atan2(v.y(), v.x())};
    speed = v.norm();
    time += 0.1;
    max_lateral = std::max(max_lateral, std::abs(p.y()));
    if (std::abs(p.x() - 5.0) < 0.1) {
      max_lateral_at_trunks = std::max(max_lateral_at_trunks, std::abs(p.y()));
    }
  }
  // Past the box (x > 5.3 + d_safe) well before the 30 s limit (9 m - 2 m at 0.6 m/s ~ 12 s).
  EXPECT_GE(pose.x, 9.0);
  EXPECT_LT(time, 20.0);
  // Beside the box: centre at least half the box width + d_safe off the path (0.5 + 0.725).
  EXPECT_GT(max_lateral, 0.5 + d_safe);
  // ... and, level with the trunks, at least d_safe inside them (2.25 - 0.10 - 0.725 = 1.425;
  // between trunks there is more room, which the clearance check above covers).
  EXPECT_GT(max_lateral_at_trunks, 0.0) << "no sample level with the trunks";
  EXPECT_LT(max_lateral_at_trunks, scenes::kRowHalfWidth - scenes::kTrunkRadius - d_safe);
}

TEST(LocalPlanner, RobotOffThePathRejoinsItWithoutCrossingIt) {
  // After a detour the robot is 1.2 m left of the path in an open row, heading along it. The plan
  // must come back to the path without swinging past it to the right (a Phi_0 fitted to samples
  // that start on the path jumps sideways and overshoots, and its control points then decide the
  // side of any detour), and be back on it within the horizon.
  LocalPlanner planner{Parameters{}};
  const auto scene = scenes::openRow();
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 3.0, 1.2, 0.0, 0.6, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason;
  double min_y = INFINITY;
  for (const auto& q : r.samples) min_y = std::min(min_y, q.y);
  EXPECT_GT(min_y, -0.05);
  EXPECT_LT(std::abs(r.samples.back().y), 0.05);
  for (const auto& g : r.guide_path) EXPECT_GT(g.y(), -0.05) << "guide point at x = " << g.x();
}

TEST(LocalPlanner, RobotBesideABoxSeenFromOneSideKeepsToThatSide) {
  // Recorded in the closed loop (orchard_nav_closed_loop, ci_smoke with a 0.6 m box): beside the
  // box, the LiDAR sees only the box's near side (its front is behind the sensor, its far sides
  // hidden), i.e. a 0.6 m line of points at y = -0.33. The robot at (4.48, -1.26), heading -0.14
  // rad at 0.58 m/s, must keep passing on its side with d_safe, not turn back across the box.
  Parameters params = unboundedSolveTime();
  params.clearance_margin = 0.3;
  LocalPlanner planner{params};
  scenes::Scene scene;
  scene.path = scenes::straightPath(0.0, 20.0);
  scenes::appendTreeRows(scene.cloud, -4.0, 23.0);
  for (double x = 4.7; x <= 5.3 + 1e-9; x += 0.05) {
    for (int h = 1; h <= 5; ++h) {
      scene.cloud.emplace_back(static_cast<float>(x), -0.33f, static_cast<float>(0.2 * h));
    }
  }
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 4.48, -1.26, -0.14, 0.58, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason;
  for (const auto& q : r.samples) {
    if (q.x < 5.3 + params.safeDistance()) {
      EXPECT_LT(q.y, -0.9) << "at x = " << q.x;
    }
    EXPECT_GE(clearance({q.x, q.y}, scene.cloud), params.safeDistance() - 1e-6) << "at x = " << q.x;
  }
}

TEST(LocalPlanner, BlockedRowGivesAStoppingPlanWithItsReason) {
  Parameters params = unboundedSolveTime();
  LocalPlanner planner{params};
  const auto scene = scenes::blockedRow(5.0);
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 1.0, 0.0, 0.0, 0.6, 3.0));
  EXPECT_EQ(r.status, PlanStatus::kBlocked);
  EXPECT_NE(r.reason.find("guiding path"), std::string::npos) << r.reason;
  EXPECT_FALSE(r.trajectory.has_value());
  ASSERT_FALSE(r.samples.empty());
  // Braking at a_max from 0.6 m/s: 0.6^2 / (2 * 1.0) = 0.18 m, 0.6 s, ending at rest.
  EXPECT_NEAR(r.samples.back().x, 1.18, 1e-9);
  EXPECT_NEAR(r.samples.back().t, 3.6, 1e-9);
  EXPECT_DOUBLE_EQ(r.samples.back().v, 0.0);
  for (const auto& s : r.samples) EXPECT_DOUBLE_EQ(s.y, 0.0);
}

TEST(LocalPlanner, HotStartNeedsFewerIterationsThanColdStartOnTheNextCycle) {
  const auto scene = scenes::rowWithObstacle(6.0);
  LocalPlanner hot_planner{Parameters{}};
  const PlanningResult first =
      hot_planner.plan(scenes::makeRequest(scene, 1.0, 0.0, 0.0, 0.6, 0.0));
  ASSERT_TRUE(first.ok()) << first.reason;
  const Eigen::Vector2d p = first.trajectory->value(0.1);
  const Eigen::Vector2d v = first.trajectory->derivative(0.1, 1);
  const PlanningRequest next =
      scenes::makeRequest(scene, p.x(), p.y(), std::atan2(v.y(), v.x()), v.norm(), 0.1);
  const PlanningResult hot = hot_planner.plan(next);
  LocalPlanner cold_planner{Parameters{}};
  const PlanningResult cold = cold_planner.plan(next);
  ASSERT_TRUE(hot.ok() && cold.ok());
  EXPECT_TRUE(hot.stats.hot_started);
  EXPECT_FALSE(cold.stats.hot_started);
  EXPECT_LT(hot.stats.iterations, cold.stats.iterations);
}

TEST(LocalPlanner, NextPlanStartsOnThePreviousPlanWithinTheToleranceAndAtTheRobotBeyond) {
  const auto scene = scenes::rowWithObstacle(6.0);
  // A plan bending round the box; then the robot 0.4 s later, but only as far as the plan was at
  // 0.3 s (it lags the plan's timing) and 0.1 m to its right.
  const Parameters params = unboundedSolveTime();
  auto secondPlan = [&](const Parameters& p, double offset, Eigen::Vector2d* on_first) {
    LocalPlanner planner{p};
    const PlanningResult first = planner.plan(scenes::makeRequest(scene, 1.0, 0.0, 0.0, 0.6, 0.0));
    EXPECT_TRUE(first.ok()) << first.reason;
    const Eigen::Vector2d v = first.trajectory->derivative(0.3, 1);
    const Eigen::Vector2d right = Eigen::Vector2d(v.y(), -v.x()).normalized();
    *on_first = first.trajectory->value(0.3);
    const Eigen::Vector2d robot = *on_first + offset * right;
    return planner.plan(
        scenes::makeRequest(scene, robot.x(), robot.y(), std::atan2(v.y(), v.x()), 0.6, 0.4));
  };
  Eigen::Vector2d on_first;
  const PlanningResult within = secondPlan(params, 0.1, &on_first);
  ASSERT_TRUE(within.ok()) << within.reason;
  EXPECT_TRUE(within.stats.started_on_previous_plan);
  // No jump: the new plan starts where the robot is on the previous one, not at the robot.
  EXPECT_NEAR((within.trajectory->value(0.0) - on_first).norm(), 0.0, 2e-3);
  EXPECT_NEAR(within.samples.front().x, on_first.x(), 2e-3);
  EXPECT_NEAR(within.samples.front().y, on_first.y(), 2e-3);

  const PlanningResult beyond = secondPlan(params, 0.3, &on_first);
  ASSERT_TRUE(beyond.ok()) << beyond.reason;
  EXPECT_FALSE(beyond.stats.started_on_previous_plan);
  EXPECT_NEAR((beyond.trajectory->value(0.0) - on_first).norm(), 0.3, 2e-3);

  Parameters paper = params;
  paper.start_on_previous_plan = false;
  const PlanningResult at_robot = secondPlan(paper, 0.1, &on_first);
  ASSERT_TRUE(at_robot.ok()) << at_robot.reason;
  EXPECT_FALSE(at_robot.stats.started_on_previous_plan);
  EXPECT_NEAR((at_robot.trajectory->value(0.0) - on_first).norm(), 0.1, 2e-3);
}

TEST(LocalPlanner, RobotInsideTheSafetyDistanceStops) {
  LocalPlanner planner{Parameters{}};
  const auto scene = scenes::rowWithObstacle(6.0);
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 5.5, 0.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(r.status, PlanStatus::kStartInCollision);
  ASSERT_EQ(r.samples.size(), 1u);  // standing still: one sample at the pose
  EXPECT_DOUBLE_EQ(r.samples[0].x, 5.5);
  EXPECT_DOUBLE_EQ(r.samples[0].v, 0.0);
}

TEST(LocalPlanner, RobotInsideTheCircumscribedRadiusOfABoxStops) {
  // Box side at y = 0.5; robot centre at y = 1.1: 0.60 m < r = hypot(0.5, 0.375) = 0.625 m, a
  // corner of the footprint may touch the box: no escape.
  LocalPlanner planner{Parameters{}};
  const auto scene = scenes::rowWithBox(5.0);
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 5.0, 1.1, 0.0, 0.6, 0.0));
  EXPECT_EQ(r.status, PlanStatus::kStartInCollision) << r.reason;
  EXPECT_FALSE(r.trajectory.has_value());
}

TEST(LocalPlanner, RobotInsideTheSafetyDistanceButClearOfTheBoxEscapes) {
  // Box side at y = 0.5; robot centre at (5.0, 1.2) heading +x at 0.6 m/s: 0.70 m from the box,
  // inside d_safe = 0.725 m but outside r = 0.625 m (a tracking error beside the obstacle). The
  // plan must exist, never come closer than the start (minus the escape tolerance: >= 0.67 m),
  // and end out of d_safe. The trunks level with the box are 2.25 - 1.2 - 0.10 = 0.95 m away.
  Parameters params = unboundedSolveTime();
  LocalPlanner planner{params};
  const auto scene = scenes::rowWithBox(5.0);
  const double d_start = 0.70;
  ASSERT_NEAR(clearance(Eigen::Vector2d(5.0, 1.2), scene.cloud), d_start, 1e-6);
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 5.0, 1.2, 0.0, 0.6, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NEAR(r.stats.start_clearance, d_start - LocalPlanner::kEscapeTolerance, 1e-6);
  const UniformBSpline& traj = *r.trajectory;
  bool out = false;
  for (double t = 0.0; t <= traj.duration(); t += 0.02) {
    const double c = clearance(traj.value(t), scene.cloud);
    ASSERT_GE(c, d_start - LocalPlanner::kEscapeTolerance) << "t = " << t;
    if (c >= params.safeDistance()) out = true;
    if (out) {
      ASSERT_GE(c, params.safeDistance()) << "back inside d_safe at t = " << t;
    }
  }
  EXPECT_TRUE(out);
  // It moves on past the box (x > 5.3), not back or to a stop.
  EXPECT_GT(traj.value(traj.duration()).x(), 5.3 + params.safeDistance());
}

TEST(LocalPlanner, RobotAtRestHeadingPastABoxCornerJustOutsideTheSafetyDistanceEscapes) {
  // Where ci_smoke's robot once stopped: at rest at (4.01, 0.767) heading 1.04 rad, 0.740 m from
  // the box corner (4.7, 0.5) (hypot(0.69, 0.267)), within d_safe + 0.03 m. Straight ahead comes
  // closer to the corner (heading . (corner - robot) > 0), so the plan must leave bent away and
  // never come closer than the start minus the tolerance.
  Parameters params = unboundedSolveTime();
  LocalPlanner planner{params};
  const auto scene = scenes::rowWithBox(5.0);
  const double d_start = std::hypot(0.69, 0.267);
  ASSERT_NEAR(clearance(Eigen::Vector2d(4.01, 0.767), scene.cloud), d_start, 1e-6);
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 4.01, 0.767, 1.04, 0.0, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason;
  const UniformBSpline& traj = *r.trajectory;
  for (double t = 0.0; t <= traj.duration(); t += 0.02) {
    ASSERT_GE(clearance(traj.value(t), scene.cloud),
              std::min(params.safeDistance(), d_start - LocalPlanner::kEscapeTolerance))
        << "t = " << t;
  }
  EXPECT_GT(traj.value(traj.duration()).x(), 5.3 + params.safeDistance());
}

TEST(LocalPlanner, EndOfThePathIsReportedAsGoalReached) {
  LocalPlanner planner{Parameters{}};
  const auto scene = scenes::openRow();
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 40.0, 0.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(r.status, PlanStatus::kGoalReached);
}

TEST(LocalPlanner, ApproachingThePathEndSlowsToAStop) {
  LocalPlanner planner{Parameters{}};
  const auto scene = scenes::openRow();
  const PlanningResult r = planner.plan(scenes::makeRequest(scene, 36.0, 0.0, 0.0, 0.6, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_NEAR(r.samples.back().x, 40.0, 1e-6);
  EXPECT_NEAR(r.samples.back().v, 0.0, 1e-9);
}

TEST(LocalPlanner, CurvatureExtensionLowersThePolygonCurvature) {
  // Measured against the paper's form: same scene, extension off and on.
  const auto scene = scenes::rowWithObstacle(6.0);
  const auto req = scenes::makeRequest(scene, 1.0, 0.0, 0.0, 0.6, 0.0);
  auto maxCurvature = [](const UniformBSpline& s) {
    const auto& q = s.controlPoints();
    double k = 0.0;
    for (int i = 1; i + 1 < q.cols(); ++i) {
      k = std::max(k, CurvatureCost::mengerCurvature(q.col(i - 1), q.col(i), q.col(i + 1)));
    }
    return k;
  };
  // Unbounded solve time: under load the 20 ms wall-time budget once cut the solve short here.
  Parameters paper = unboundedSolveTime();
  const PlanningResult off = LocalPlanner(paper).plan(req);
  ASSERT_TRUE(off.ok()) << off.reason;
  const double k_off = maxCurvature(*off.trajectory);
  Parameters ext = paper;
  ext.curvature_max = 0.6 * k_off;
  ext.lambda_curvature = 10.0;
  const PlanningResult on = LocalPlanner(ext).plan(req);
  ASSERT_TRUE(on.ok()) << on.reason;
  EXPECT_LT(maxCurvature(*on.trajectory), 0.85 * k_off) << "k_off = " << k_off;
}

TEST(LocalPlanner, InvalidRequestsAreRefusedWithAReason) {
  Parameters params;
  params.max_obstacle_points = 100;
  LocalPlanner planner{params};
  const auto scene = scenes::openRow();
  auto expectInvalid = [&](const PlanningRequest& req, const std::string& fragment) {
    const PlanningResult r = planner.plan(req);
    EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
    EXPECT_NE(r.reason.find(fragment), std::string::npos) << r.reason;
    EXPECT_FALSE(r.trajectory.has_value());
  };
  PlanningRequest req = scenes::makeRequest(scene, 1.0, 0.0, 0.0, 0.6, 0.0);
  req.obstacle_points.clear();
  PlanningRequest bad = req;
  bad.path.clear();
  expectInvalid(bad, "at least 2 points");
  bad = req;
  bad.pose.theta = NAN;
  expectInvalid(bad, "pose");
  bad = req;
  bad.path[3].x() = INFINITY;
  expectInvalid(bad, "task path point 3");
  bad = req;
  bad.path_speeds = {0.5};
  expectInvalid(bad, "path_speeds");
  bad = req;
  bad.obstacle_points = scene.cloud;  // thousands > 100
  expectInvalid(bad, "max_obstacle_points");
  bad = req;
  bad.obstacle_points_2d = {{1.0, NAN}};
  expectInvalid(bad, "not finite");
  // An empty cloud is valid: nothing around.
  EXPECT_TRUE(planner.plan(req).ok());
}

TEST(LocalPlanner, ConstructorValidatesParameters) {
  Parameters p;
  p.horizon = -1.0;
  EXPECT_THROW(LocalPlanner{p}, std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::planner
