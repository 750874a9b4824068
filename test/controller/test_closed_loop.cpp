// Closed loop against an ideal unicycle (unicycle.hpp): the controller paper's patterns x spacings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "orchard_nav/controller/patterns.hpp"
#include "unicycle.hpp"

namespace orchard_nav::controller {
namespace {

using testing::closestApproach;
using testing::runClosedLoop;
using testing::Trace;

constexpr double kTimeLimit = 200.0;  // [s] of simulated time; the slowest run needs ~120 s

struct Case {
  Pattern pattern;
  double spacing;
  double min_turning_radius = 0.10;  // Table 1; 0.40 = the sim vehicle's 1.5 rad/s at 0.6 m/s
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << toString(c.pattern) << " at " << c.spacing << " m, R_min " << c.min_turning_radius;
}

std::string name(const ::testing::TestParamInfo<Case>& info) {
  return toString(info.param.pattern) + "_" +
         std::to_string(static_cast<int>(info.param.spacing * 10)) + "dm_rmin" +
         std::to_string(static_cast<int>(info.param.min_turning_radius * 100)) + "cm";
}

Trace drive(const Parameters& p, const Mission& m) {
  TrackController c(p);
  const Pose2D start{m[0].pose.x, m[0].pose.y, m[0].pose.theta};
  c.setMission(m, start, 0.0);
  return runClosedLoop(c, start, kTimeLimit);
}

class PatternLoop : public ::testing::TestWithParam<Case> {};

TEST_P(PatternLoop, ClippedReachesEveryWaypointWithinKappaMax) {
  Parameters p;  // Table 1 defaults
  p.min_turning_radius = GetParam().min_turning_radius;
  const Mission m = makePattern(GetParam().pattern, GetParam().spacing, p.v_nom);
  const Trace t = drive(p, m);
  ASSERT_TRUE(t.finished) << "not finished after " << kTimeLimit << " s";
  const std::vector<double> e = closestApproach(t, m);
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_LT(e[i], p.reach_radius) << "waypoint " << i;
  }
  EXPECT_LE(t.max_abs_kappa, p.maxCurvature());
  for (const Command& c : t.commands) {
    EXPECT_GE(c.v, 0.0);
    if (c.state == State::kAlign || c.state == State::kGoto) {
      EXPECT_GT(c.v, 0.0) << "turned in place";
    }
  }
}

TEST_P(PatternLoop, PurePursuitFinishes) {
  Parameters p;
  p.mode = Mode::kPurePursuit;
  const Mission m = makePattern(GetParam().pattern, GetParam().spacing, p.v_nom);
  const Trace t = drive(p, m);
  ASSERT_TRUE(t.finished);
  // The law is bounded by construction: |kappa| <= 2 / L.
  EXPECT_LE(t.max_abs_kappa, 2.0 / p.lookahead_distance + 1e-12);
}

INSTANTIATE_TEST_SUITE_P(AllPatterns, PatternLoop,
                         ::testing::Values(Case{Pattern::kStraight, 2.0},
                                           Case{Pattern::kStraight, 1.0},
                                           Case{Pattern::kStraight, 0.5},
                                           Case{Pattern::kCurved, 2.0}, Case{Pattern::kCurved, 1.0},
                                           Case{Pattern::kCurved, 0.5}, Case{Pattern::kZigZag, 2.0},
                                           Case{Pattern::kZigZag, 1.0},
                                           Case{Pattern::kZigZag, 0.5}),
                         name);

// kappa_max 2.5 rad/m: the clip binds at the zig-zag's 90-degree corners, where the law alone
// circled the next waypoint for ever at 1.0 and 0.5 m spacing (Align's arc and straight escape).
INSTANTIATE_TEST_SUITE_P(
    VehicleLimit, PatternLoop,
    ::testing::Values(Case{Pattern::kCurved, 2.0, 0.4}, Case{Pattern::kCurved, 1.0, 0.4},
                      Case{Pattern::kCurved, 0.5, 0.4}, Case{Pattern::kZigZag, 2.0, 0.4},
                      Case{Pattern::kZigZag, 1.0, 0.4}, Case{Pattern::kZigZag, 0.5, 0.4}),
    name);

TEST(ClosedLoop, TheLastWaypointIsPassedAtItsClosestApproach) {
  // The run ends level with the last waypoint, not on entering its 0.15 m reach radius: on the
  // straight line it is passed within millimetres, on the 8 m arc within the chord's error.
  const Parameters p;
  const Mission line = makePattern(Pattern::kStraight, 2.0, p.v_nom);
  const Trace on_line = drive(p, line);
  ASSERT_TRUE(on_line.finished);
  EXPECT_LT(closestApproach(on_line, line).back(), 0.005);
  const Mission arc = makePattern(Pattern::kCurved, 1.0, p.v_nom);
  const Trace on_arc = drive(p, arc);
  ASSERT_TRUE(on_arc.finished);
  EXPECT_LT(closestApproach(on_arc, arc).back(), 0.03);
}

TEST(ClosedLoop, UnclippedExceedsKappaMaxOnTheZigZagWhereClippedDoesNot) {
  // With Table 1's kappa_max = 10 rad/m the law dtheta / max(d, 0.25) can exceed the bound only
  // for |dtheta| > 2.5 rad, so to see the difference the bound is tightened to R_min = 0.5 m
  // (kappa_max = 2 rad/m). The 90-degree zig-zag at 0.5 m spacing demands more than that.
  Parameters p;
  p.min_turning_radius = 0.5;
  const Mission m = makePattern(Pattern::kZigZag, 0.5, p.v_nom);
  p.mode = Mode::kUnclippedP2P;
  const Trace unclipped = drive(p, m);
  p.mode = Mode::kClippedP2P;
  const Trace clipped = drive(p, m);
  EXPECT_GT(unclipped.max_abs_kappa, 2.0);
  EXPECT_LE(clipped.max_abs_kappa, 2.0);
  EXPECT_TRUE(unclipped.finished);
  EXPECT_TRUE(clipped.finished);
}

TEST(ClosedLoop, PurePursuitOnAnArcCommandsOneOverR) {
  // Textbook steady state: on a circle of radius R the lookahead point is a chord L ahead,
  // sin(alpha) = L / (2R), so kappa = 2 sin(alpha) / L = 1 / R = 1 / 8 = 0.125 rad/m.
  // Dense waypoints (0.5 m chords) approximate the circle; check the middle third of the run.
  Parameters p;
  p.mode = Mode::kPurePursuit;
  const Mission m = curvedPattern(8.0, 10.0, 0.5, p.v_nom);
  const Trace t = drive(p, m);
  ASSERT_TRUE(t.finished);
  const std::size_t n = t.commands.size();
  for (std::size_t k = n / 3; k < 2 * n / 3; ++k) {
    EXPECT_NEAR(t.commands[k].kappa, 0.125, 0.01) << "cycle " << k;
  }
}

TEST(ClosedLoop, PurePursuitCutsZigZagCorners) {
  // Textbook Pure Pursuit chases a point L ahead, so it passes inside 90-degree corners: at
  // least one corner is missed by more than the reach radius, unlike the P2P follower.
  Parameters p;
  p.mode = Mode::kPurePursuit;
  const Mission m = makePattern(Pattern::kZigZag, 2.0, p.v_nom);
  const Trace t = drive(p, m);
  ASSERT_TRUE(t.finished);
  const std::vector<double> e = closestApproach(t, m);
  EXPECT_GT(*std::max_element(e.begin(), e.end()), p.reach_radius);
}

TEST(ClosedLoop, PausesAtAZeroSpeedWaypoint) {
  // Straight 4 m, pause at x = 2: the robot stands still for pause_duration = 2 s = 20 cycles
  // (at least; the count also includes the cycle that enters Pause).
  const Parameters p;
  const Mission m = Mission::fromPosesAndSpeeds({{0, 0, 0}, {2, 0, 0}, {4, 0, 0}}, {0.6, 0.0, 0.6});
  const Trace t = drive(p, m);
  ASSERT_TRUE(t.finished);
  int paused = 0;
  for (const Command& c : t.commands) paused += c.state == State::kPause ? 1 : 0;
  EXPECT_GE(paused, 20);
  EXPECT_LE(paused, 21);
}

TEST(ClosedLoop, PurePursuitStopsAtAZeroSpeedWaypoint) {
  // Pure Pursuit must not run through a pause: its lookahead ends at the stop.
  Parameters p;
  p.mode = Mode::kPurePursuit;
  const Mission m = Mission::fromPosesAndSpeeds({{0, 0, 0}, {2, 0, 0}, {4, 0, 0}}, {0.6, 0.0, 0.6});
  const Trace t = drive(p, m);
  ASSERT_TRUE(t.finished);
  int paused = 0;
  for (const Command& c : t.commands) paused += c.state == State::kPause ? 1 : 0;
  EXPECT_GE(paused, 20);
  EXPECT_LT(closestApproach(t, m)[1], p.reach_radius);
}

}  // namespace
}  // namespace orchard_nav::controller
