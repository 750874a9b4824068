// Avoidance and waypoint metrics on synthetic trajectories with answers worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/evaluation/avoidance_metrics.hpp"
#include "orchard_nav/evaluation/waypoint_metrics.hpp"
#include "synthetic_trajectories.hpp"

namespace orchard_nav::evaluation {
namespace {

AvoidanceScene straightRow() {
  return {Polyline({{0, 0}, {20, 0}}), Obstacles{}, Footprint{1.0, 0.6, 0.0}};
}

TEST(AvoidanceMetrics, StraightLineOffsetByThirtyCentimetres) {
  // y = 0.3 for x = 0.6 t, t in [0, 20]: e = +0.3 everywhere (left of the path), so
  // max |e| = 0.3, the paper's margin 2.25 - 0.3 = 1.95, RMS 0.3, heading deviation 0; the
  // whole run is above the 0.05 m threshold: the "manoeuvre" spans [0, 20] s and 12 m.
  const auto tr = test::graphTrajectory(
      0.6, 20.0, 0.05, [](double) { return 0.3; }, [](double) { return 0.0; });
  const auto m = computeAvoidanceMetrics(tr, straightRow());
  EXPECT_NEAR(m.max_abs_lateral_deviation, 0.3, 1e-12);
  EXPECT_NEAR(m.signed_lateral_deviation_at_max, 0.3, 1e-12);
  EXPECT_NEAR(m.paper_safety_margin, 1.95, 1e-12);
  EXPECT_NEAR(m.rms_lateral_deviation, 0.3, 1e-12);
  EXPECT_NEAR(m.max_abs_heading_deviation, 0.0, 1e-12);
  ASSERT_TRUE(m.avoidance_detected);
  EXPECT_DOUBLE_EQ(m.avoidance_start_time, 0.0);
  EXPECT_DOUBLE_EQ(m.avoidance_end_time, 20.0);
  EXPECT_NEAR(m.avoidance_path_length, 12.0, 1e-9);
  EXPECT_NEAR(m.final_abs_lateral_deviation, 0.3, 1e-12);
  EXPECT_TRUE(std::isinf(m.min_footprint_clearance));  // no obstacles
}

TEST(AvoidanceMetrics, HalfSineBumpOfKnownAmplitude) {
  // y = A sin(π (x - x0) / D) for x in [x0, x0 + D], else 0, with A = 1.3 m, x0 = 3 m,
  // D = 6 m, x = 0.6 t (so the bump lasts T = D / 0.6 = 10 s, from t = 5 s to 15 s).
  //  - max |e| = A = 1.3 at x = 6 m, t = 10 s (on the 0.01 s grid);
  //  - margin 2.25 - 1.3 = 0.95 m;
  //  - |e| = 0.05 at t = 5 + (T/π) asin(0.05/1.3) = 5 + 0.122457 s, and symmetrically at
  //    15 - 0.122457 s: duration 10 - 0.244914 = 9.755086 s;
  //  - heading deviation is largest where the slope is: atan(A π / D) = atan(0.680678)
  //    = 0.597640 rad at the bump's ends (t = 5 s first).
  constexpr double A = 1.3, x0 = 3.0, D = 6.0, v = 0.6;
  auto f = [&](double x) {
    return (x > x0 && x < x0 + D) ? A * std::sin(M_PI * (x - x0) / D) : 0.0;
  };
  auto df = [&](double x) {
    return (x >= x0 && x <= x0 + D) ? A * M_PI / D * std::cos(M_PI * (x - x0) / D) : 0.0;
  };
  const auto tr = test::graphTrajectory(v, 25.0, 0.01, f, df);
  const auto m = computeAvoidanceMetrics(tr, straightRow());
  EXPECT_NEAR(m.max_abs_lateral_deviation, 1.3, 1e-9);
  EXPECT_NEAR(m.time_of_max_lateral_deviation, 10.0, 1e-9);
  EXPECT_NEAR(m.paper_safety_margin, 0.95, 1e-9);
  ASSERT_TRUE(m.avoidance_detected);
  EXPECT_NEAR(m.avoidance_start_time, 5.122457, 2e-4);  // linear interpolation on a 0.01 s grid
  EXPECT_NEAR(m.avoidance_end_time, 14.877543, 2e-4);
  EXPECT_NEAR(m.avoidance_duration, 9.755086, 4e-4);
  EXPECT_NEAR(m.avoidance_start_position.x, 0.6 * 5.122457, 2e-4);
  EXPECT_NEAR(m.avoidance_start_station, 0.6 * 5.122457, 2e-4);
  EXPECT_NEAR(m.max_abs_heading_deviation, 0.597640, 1e-5);
  EXPECT_NEAR(m.time_of_max_heading_deviation, 5.0, 0.011);  // first slope sample at x0
  EXPECT_NEAR(m.post_avoidance_max_abs_lateral_deviation, 0.0, 1e-12);
  // On the 0.2 s log the peak sample is still t = 10 s; the crossings move by < 1 mm of |e|.
  const auto e = evaluateAvoidanceTrial(tr, straightRow());
  EXPECT_EQ(e.logged.samples, 126u);  // 0, 0.2, ..., 25.0
  EXPECT_NEAR(e.logged.max_abs_lateral_deviation, 1.3, 1e-9);
  EXPECT_NEAR(e.logged.avoidance_duration, 9.755086, 0.01);
}

TEST(AvoidanceMetrics, TrapezoidManoeuvreHasAnExactPathLength) {
  // x = t (1 m/s); y ramps 0 -> 1 over x in [2, 3], holds 1 to x = 5, back to 0 at x = 6.
  // Threshold 0.05 is crossed at x = 2.05 and 5.95: duration 3.9 s. Path length between them:
  // 2 ramps of (1 - 0.05)·√2 plus the 2 m flat = 2 + 1.9·√2 = 4.687006 m. Total run (8 s):
  // 2 + √2 + 2 + √2 + 2 = 6 + 2√2.
  auto f = [](double x) {
    if (x <= 2 || x >= 6) return 0.0;
    if (x < 3) return x - 2;
    if (x <= 5) return 1.0;
    return 6 - x;
  };
  auto df = [](double x) { return (x > 2 && x < 3) ? 1.0 : (x > 5 && x < 6) ? -1.0 : 0.0; };
  const auto tr = test::graphTrajectory(1.0, 8.0, 0.01, f, df);
  const auto m = computeAvoidanceMetrics(tr, straightRow());
  ASSERT_TRUE(m.avoidance_detected);
  EXPECT_NEAR(m.avoidance_start_time, 2.05, 1e-9);
  EXPECT_NEAR(m.avoidance_end_time, 5.95, 1e-9);
  EXPECT_NEAR(m.avoidance_duration, 3.9, 1e-9);
  EXPECT_NEAR(m.avoidance_path_length, 2 + 1.9 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(m.total_path_length, 6 + 2 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(m.max_abs_heading_deviation, M_PI / 4, 1e-12);
}

TEST(AvoidanceMetrics, PaperSpanEndsWhereTheRobotPassesTheObstaclesFarEnd) {
  // The trapezoid above around a 1 m deep box centred at x = 4 (far end x = 4.5), a circle far
  // ahead at x = 10 (not the avoided one). Start x = 2.05 (t = 2.05 s), peak at x = 3 (first
  // sample at |e| = 1), cleared at x = 4.5, end x = 5.95. Paper's span: 2.45 s over the ramp
  // (1 - 0.05)·√2 and 1.5 m of flat; return leg: 1.45 s, 0.5 m flat and the other ramp.
  auto f = [](double x) {
    if (x <= 2 || x >= 6) return 0.0;
    if (x < 3) return x - 2;
    if (x <= 5) return 1.0;
    return 6 - x;
  };
  auto df = [](double x) { return (x > 2 && x < 3) ? 1.0 : (x > 5 && x < 6) ? -1.0 : 0.0; };
  const auto tr = test::graphTrajectory(1.0, 8.0, 0.01, f, df);
  AvoidanceScene scene = straightRow();
  scene.obstacles.boxes.push_back({4.0, -0.3, 0.0, 1.0, 0.4});
  scene.obstacles.circles.push_back({10.0, 0.0, 0.3});
  const auto m = computeAvoidanceMetrics(tr, scene);
  ASSERT_TRUE(m.avoidance_detected);
  const AvoidanceSpan& a = m.span;
  EXPECT_EQ(a.obstacle, "box 0");
  EXPECT_NEAR(a.obstacle_far_station, 4.5, 1e-9);
  EXPECT_NEAR(a.start_station, 2.05, 1e-9);
  EXPECT_NEAR(a.peak_station, 3.0, 1e-6);
  EXPECT_NEAR(a.clear_station, 4.5, 1e-9);
  EXPECT_NEAR(a.end_station, 5.95, 1e-9);
  EXPECT_NEAR(a.clear_time, 4.5, 1e-9);
  EXPECT_NEAR(a.paper_duration, 2.45, 1e-9);
  EXPECT_NEAR(a.paper_path_length, 1.5 + 0.95 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(a.return_duration, 1.45, 1e-9);
  EXPECT_NEAR(a.return_path_length, 0.5 + 0.95 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(a.paper_duration + a.return_duration, m.avoidance_duration, 1e-9);
  // Without a box or circle there is nothing to clear: stations only.
  const auto bare = computeAvoidanceMetrics(tr, straightRow());
  EXPECT_TRUE(bare.span.obstacle.empty());
  EXPECT_NEAR(bare.span.start_station, 2.05, 1e-9);
  EXPECT_TRUE(std::isnan(bare.span.paper_duration));
}

TEST(AvoidanceMetrics, OvershootWithinTheMergeGapBelongsToTheManoeuvre) {
  // A 1 m bump on x in [2, 6] (x = t), then an overshoot of -0.2 m on x in [6.5, 7.5]:
  // the gap between the excursions (|e| crosses 0.05 at 6 - (4/π) asin 0.05 = 5.936 and at
  // 6.625) is 0.69 s < 1 s,
  // so with the default merge_gap they form one manoeuvre ending at the overshoot's end
  // (7.5 - 0.05/0.2·0.5 = 7.375 s); with merge_gap 0.1 s the manoeuvre ends near 6 s and the
  // overshoot (0.2 m) is the post-avoidance deviation.
  auto f = [](double x) {
    if (x > 2 && x < 6) return std::sin(M_PI * (x - 2) / 4);
    if (x > 6.5 && x < 7.5) return -0.2 * (1 - std::abs(x - 7.0) / 0.5);
    return 0.0;
  };
  auto df = [](double) { return 0.0; };
  const auto tr = test::graphTrajectory(1.0, 10.0, 0.01, f, df);
  const auto merged = computeAvoidanceMetrics(tr, straightRow());
  EXPECT_NEAR(merged.avoidance_end_time, 7.375, 1e-6);
  EXPECT_NEAR(merged.post_avoidance_max_abs_lateral_deviation, 0.0, 1e-12);
  AvoidanceParameters p;
  p.merge_gap = 0.1;
  const auto split = computeAvoidanceMetrics(tr, straightRow(), p);
  EXPECT_LT(split.avoidance_end_time, 6.0);
  EXPECT_NEAR(split.post_avoidance_max_abs_lateral_deviation, 0.2, 1e-9);
}

TEST(AvoidanceMetrics, NoManoeuvreAndBadInput) {
  const auto tr = test::graphTrajectory(
      0.6, 10.0, 0.1, [](double) { return 0.01; }, [](double) { return 0.0; });
  const auto m = computeAvoidanceMetrics(tr, straightRow());
  EXPECT_FALSE(m.avoidance_detected);
  EXPECT_TRUE(std::isnan(m.avoidance_duration));
  EXPECT_TRUE(std::isnan(m.avoidance_path_length));
  AvoidanceParameters bad;
  bad.deviation_threshold = 0.0;
  EXPECT_THROW(computeAvoidanceMetrics(tr, straightRow(), bad), std::invalid_argument);
  EXPECT_THROW(computeAvoidanceMetrics(Trajectory{tr.front()}, straightRow()),
               std::invalid_argument);
}

TEST(WaypointMetrics, ClosestApproachErrorsAtKnownDistances) {
  // The robot drives y = 0 from x = 0 to 10 (1 cm steps). Waypoints (2, 0.1), (5, -0.2),
  // (8, 0) and (12, 0) are 0.1, 0.2, 0 and 2.0 m from the nearest sample (the last one from the
  // end point (10, 0)). MAE = 2.3/4 = 0.575; RMSE = sqrt((0.01 + 0.04 + 0 + 4)/4)
  // = sqrt(1.0125) = 1.006231; max = 2.0 at waypoint 3.
  const auto tr = test::graphTrajectory(
      1.0, 10.0, 0.01, [](double) { return 0.0; }, [](double) { return 0.0; });
  const auto m = computeWaypointMetrics(tr, {{2, 0.1}, {5, -0.2}, {8, 0}, {12, 0}});
  ASSERT_EQ(m.errors.size(), 4u);
  EXPECT_NEAR(m.errors[0], 0.1, 1e-9);
  EXPECT_NEAR(m.errors[1], 0.2, 1e-9);
  EXPECT_NEAR(m.errors[2], 0.0, 1e-9);
  EXPECT_NEAR(m.errors[3], 2.0, 1e-9);
  EXPECT_NEAR(m.mae, 0.575, 1e-9);
  EXPECT_NEAR(m.rmse, std::sqrt(1.0125), 1e-9);
  EXPECT_NEAR(m.max, 2.0, 1e-9);
  EXPECT_EQ(m.worst_waypoint, 3u);
  // A straight line: ω = 0 so κ(ω/v) = 0, and collinear samples have Menger curvature 0.
  EXPECT_NEAR(m.kappa_max_twist, 0.0, 1e-12);
  EXPECT_NEAR(m.kappa_max_geometric, 0.0, 1e-9);
}

TEST(WaypointMetrics, KappaMaxOfACircle) {
  // R = 0.8 m at 0.4 m/s: κ = 1.25 rad/m from both ω/v and the geometry of the 0.2 s log.
  const auto tr = test::circleTrajectory(0.8, 0.4, 12.0, 0.01);
  const auto e = evaluateWaypointTrial(tr, {{0, 0}});
  EXPECT_NEAR(e.logged.kappa_max_twist, 1.25, 1e-9);
  EXPECT_NEAR(e.logged.kappa_max_geometric, 1.25, 1e-9);
  EXPECT_NEAR(e.full_rate.kappa_max_geometric, 1.25, 1e-6);
  EXPECT_NEAR(e.logged.mae, 0.0, 1e-12);  // the start sample is the waypoint
}

TEST(WaypointMetrics, StandingStillHasNoCurvatureAndBadInputThrows) {
  Trajectory still;
  for (int k = 0; k < 10; ++k) still.push_back({0.1 * k, 1.0, 2.0, 0.0, 0.0, 0.3});
  const auto m = computeWaypointMetrics(still, {{1.0, 2.5}});
  EXPECT_TRUE(std::isnan(m.kappa_max_twist));      // every sample below the speed guard
  EXPECT_TRUE(std::isnan(m.kappa_max_geometric));  // every chord below the chord guard
  EXPECT_NEAR(m.max, 0.5, 1e-12);
  EXPECT_THROW(computeWaypointMetrics(still, {}), std::invalid_argument);
  EXPECT_THROW(computeWaypointMetrics(still, {{NAN, 0}}), std::invalid_argument);
  WaypointMetricsParameters bad;
  bad.curvature_min_speed = -1;
  EXPECT_THROW(computeWaypointMetrics(still, {{0, 0}}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::evaluation
