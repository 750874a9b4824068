// Table 2 metrics: the closest approach to the continuous trajectory against the paper's
// formula on samples, where the curvature peak is, and the headline table; answers worked out
// by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "orchard_nav/evaluation/waypoint_metrics.hpp"
#include "orchard_nav/evaluation/waypoint_tables.hpp"
#include "synthetic_trajectories.hpp"

namespace orchard_nav::evaluation {
namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(PointToSegmentDistance, InsideBeyondAndDegenerate) {
  EXPECT_NEAR(pointToSegmentDistance({1.0, 0.3}, {0, 0}, {2, 0}), 0.3, 1e-15);   // foot inside
  EXPECT_NEAR(pointToSegmentDistance({3.0, 0.0}, {0, 0}, {2, 0}), 1.0, 1e-15);   // past b
  EXPECT_NEAR(pointToSegmentDistance({-3.0, 4.0}, {0, 0}, {2, 0}), 5.0, 1e-15);  // before a
  EXPECT_NEAR(pointToSegmentDistance({1.0, 1.0}, {0, 0}, {0, 0}), std::sqrt(2.0), 1e-15);
  // A diagonal segment: (0, 2) is sqrt(2) from the line y = x, foot (1, 1) inside.
  EXPECT_NEAR(pointToSegmentDistance({0.0, 2.0}, {0, 0}, {2, 2}), std::sqrt(2.0), 1e-15);
}

TEST(WaypointMetrics, SegmentsRemoveTheFloorOfCoarseSamples) {
  // Samples every 0.2 s at 0.6 m/s along y = 0: x = 0, 0.12, 0.24, ... A waypoint at
  // (0.06, 0) lies halfway between two samples: 0.06 m from either, 0 from the segment.
  // (0.30, 0.01) is 0.01 from the segment [0.24, 0.36] and hypot(0.06, 0.01) from the samples.
  const auto tr = test::graphTrajectory(
      0.6, 6.0, 0.2, [](double) { return 0.0; }, [](double) { return 0.0; });
  const std::vector<Point2> w{{0.06, 0.0}, {0.30, 0.01}};
  const auto samples = computeWaypointMetrics(tr, w);
  WaypointMetricsParameters continuous;
  continuous.closest_approach = ClosestApproach::kSegments;
  const auto segments = computeWaypointMetrics(tr, w, continuous);
  EXPECT_NEAR(samples.errors[0], 0.06, 1e-9);
  EXPECT_NEAR(samples.errors[1], std::hypot(0.06, 0.01), 1e-9);
  EXPECT_NEAR(segments.errors[0], 0.0, 1e-12);
  EXPECT_NEAR(segments.errors[1], 0.01, 1e-12);
  EXPECT_NEAR(segments.mae, 0.005, 1e-12);
  EXPECT_NEAR(segments.max, 0.01, 1e-12);
  EXPECT_EQ(segments.worst_waypoint, 1u);
}

TEST(WaypointMetrics, TrialEvaluationHeadlinesTheContinuousTrajectory) {
  // 100 Hz along y = 0 at 0.6 m/s; waypoint (0.66, 0.002): the full-rate samples are 6 mm
  // apart, so x = 0.66 is a sample; the 0.2 s log has x = 0.6 and 0.72 only.
  const auto tr = test::graphTrajectory(
      0.6, 10.0, 0.01, [](double) { return 0.0; }, [](double) { return 0.0; });
  const auto e = evaluateWaypointTrial(tr, {{0.66, 0.002}});
  EXPECT_NEAR(e.continuous.mae, 0.002, 1e-9);
  EXPECT_NEAR(e.full_rate.mae, 0.002, 1e-9);
  EXPECT_NEAR(e.logged.mae, std::hypot(0.06, 0.002), 1e-9);
}

TEST(WaypointMetrics, KappaPeakIsLocatedInTime) {
  // Straight along +x at 0.5 m/s for 4 s, then a left circle of R = 0.5 m (κ = 2 rad/m) for
  // 1 s, then straight again on the new heading: the peak is 2 rad/m, inside [4, 5] s, and on
  // the arc (within 0.5 m of the arc's centre circle).
  Trajectory tr;
  const double v = 0.5, r = 0.5, dt = 0.01;
  double x = 0, y = 0, th = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * dt;
    const double omega = (t >= 4.0 && t < 5.0) ? v / r : 0.0;
    tr.push_back({t, x, y, th, v, omega});
    // Exact integration of the unicycle over dt.
    if (omega == 0.0) {
      x += v * dt * std::cos(th);
      y += v * dt * std::sin(th);
    } else {
      x += r * (std::sin(th + omega * dt) - std::sin(th));
      y -= r * (std::cos(th + omega * dt) - std::cos(th));
    }
    th += omega * dt;
  }
  const auto e = evaluateWaypointTrial(tr, {{0, 0}});
  EXPECT_NEAR(e.logged.kappa_max_geometric, 2.0, 1e-6);
  EXPECT_GE(e.logged.kappa_peak_time, 4.0);
  EXPECT_LE(e.logged.kappa_peak_time, 5.0);
  // The arc's centre is (2, 0.5): the peak lies on the circle of radius 0.5 about it.
  EXPECT_NEAR(
      std::hypot(e.logged.kappa_peak_position.x - 2.0, e.logged.kappa_peak_position.y - 0.5), 0.5,
      1e-6);
}

TEST(WaypointTables, HeadlineShowsTheContinuousErrorAndTheOtherConditions) {
  WaypointTrialEvaluation a;
  a.continuous.mae = 0.0042;
  a.continuous.errors = {0.001, 0.002, 0.0096};  // mean 0.0042; 0.0015 without the last
  a.logged.mae = 0.0311;
  a.logged.kappa_max_geometric = 0.25;
  WaypointTrialEvaluation b = a;
  b.continuous.mae = 0.0123;
  const WaypointCondition paper{
      "paper", {{"curved", 1.0, "clipped_p2p", a}, {"straight", 2.0, "pure_pursuit", a}}};
  const WaypointCondition noisy{"gnss_noise", {{"curved", 1.0, "clipped_p2p", b}}};
  const std::string t = waypointHeadlineTable(paper, {noisy});
  EXPECT_TRUE(contains(t, "MAE, 0.2 s samples (m)")) << t;
  EXPECT_TRUE(contains(t, "MAE without the last waypoint (m)")) << t;
  EXPECT_TRUE(contains(t, "MAE, gnss_noise (m)")) << t;
  // curved 1.0 clipped: ours 0.0042, the paper's 0.0096, 0.2 s 0.0311, without the last
  // waypoint 0.0015, the other condition 0.0123.
  EXPECT_TRUE(contains(t, "| curved | 1.0 | clipped_p2p | 1 | 0.0042 | 0.0096 |")) << t;
  EXPECT_TRUE(contains(t, "| 0.0311 | 0.0015 | 0.250 | 0.077 |")) << t;
  EXPECT_TRUE(contains(t, "| 0.0123 |\n")) << t;
  // The straight row has no run under gnss_noise.
  EXPECT_TRUE(contains(t, "| straight | 2.0 | pure_pursuit | 1 | 0.0042 | 0.0021 |")) << t;
  EXPECT_TRUE(contains(t, "| — |\n")) << t;
}

TEST(WaypointTables, KappaPeakTableGivesTheDistancesToTheWaypoints) {
  WaypointTrialEvaluation e;
  e.logged.kappa_max_geometric = 3.5;
  e.logged.kappa_peak_time = 15.0;
  e.logged.kappa_peak_position = {3.0, 4.0};
  // Waypoints (0, 0), (3, 3.5), (6, 8): nearest 0.5 m, last hypot(3, 4) = 5 m; 15 of 20 s.
  const std::string t = kappaPeakTable({"run a"}, {e}, {20.0}, {{{0, 0}, {3, 3.5}, {6, 8}}});
  EXPECT_TRUE(contains(t, "| run a | 3.50 | 15.0 | 0.75 | 0.50 | 5.00 |")) << t;
}

}  // namespace
}  // namespace orchard_nav::evaluation
