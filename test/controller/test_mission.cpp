// Mission validation, resampling (controller paper sec. 2.3), the timed-path helper and the
// patterns.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "orchard_nav/controller/mission.hpp"
#include "orchard_nav/controller/patterns.hpp"
#include "orchard_nav/controller/route.hpp"

namespace orchard_nav::controller {
namespace {

// Expects `f` to throw std::invalid_argument whose message contains `text`.
template <typename F>
void expectInvalid(F f, const std::string& text) {
  try {
    f();
    FAIL() << "no exception, expected one mentioning '" << text << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(MissionValidation, AcceptsAValidList) {
  const Mission m = Mission::fromPosesAndSpeeds({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}}, {0.5, 0.0, 0.3});
  ASSERT_EQ(m.size(), 3u);
  EXPECT_DOUBLE_EQ(m[1].speed, 0.0);
  // 1 + sqrt(2).
  EXPECT_NEAR(m.length(), 1.0 + std::sqrt(2.0), 1e-12);
}

TEST(MissionValidation, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expectInvalid([] { Mission::fromPosesAndSpeeds({}, {}); }, "no waypoints");
  expectInvalid(
      [] {
        Mission::fromPosesAndSpeeds({{0, 0, 0}, {1, 0, 0}}, {0.5});
      },
      "2 poses but 1 speeds");
  expectInvalid(
      [&] {
        Mission::fromPosesAndSpeeds({{0, 0, 0}, {nan, 0, 0}}, {0.5, 0.5});
      },
      "non-finite pose at waypoint 1");
  expectInvalid(
      [&] {
        Mission::fromPosesAndSpeeds({{0, 0, inf}}, {0.5});
      },
      "non-finite pose at waypoint 0");
  expectInvalid([&] { Mission::fromPosesAndSpeeds({{0, 0, 0}}, {nan}); }, "non-finite speed");
  expectInvalid(
      [] {
        Mission::fromPosesAndSpeeds({{0, 0, 0}, {1, 0, 0}}, {0.5, -0.1});
      },
      "negative speed");
  expectInvalid(
      [] {
        Mission::fromPosesAndSpeeds({{0, 0, 0}, {1, 0, 0}, {1, 0, 2}}, {0.5, 0.5, 0.5});
      },
      "waypoint 2 duplicates waypoint 1");
}

TEST(MissionValidation, NonConsecutiveRepeatsAreAllowed) {
  // A loop that returns to its start is a valid mission.
  EXPECT_NO_THROW(Mission::fromPosesAndSpeeds({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}, {0.5, 0.5, 0.5}));
}

TEST(Resample, TwoMetreSegmentAtHalfMetreInsertsThree) {
  // l = 2.0, s = 0.5: n = max(ceil(4) - 1, 0) = 3 points at 0.5, 1.0, 1.5; speeds linear from
  // 0.2 to 0.6: 0.3, 0.4, 0.5.
  const Mission m = Mission::fromPosesAndSpeeds({{0, 0, 0.7}, {2, 0, 0.9}}, {0.2, 0.6});
  const Mission r = resample(m, 0.5, 0.6);
  ASSERT_EQ(r.size(), 5u);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_NEAR(r[k].pose.x, 0.5 * k, 1e-12);
    EXPECT_NEAR(r[k].pose.y, 0.0, 1e-12);
    EXPECT_NEAR(r[k].speed, 0.2 + 0.1 * k, 1e-12);
    EXPECT_NEAR(r[k].pose.theta, 0.0, 1e-12);  // segment heading, atan2(0, 2)
  }
  // Originals keep their own headings and speeds.
  EXPECT_DOUBLE_EQ(r[0].pose.theta, 0.7);
  EXPECT_DOUBLE_EQ(r[4].pose.theta, 0.9);
  EXPECT_DOUBLE_EQ(r[4].speed, 0.6);
}

TEST(Resample, CountsFollowTheCeilingRule) {
  // Segments of length 0.4, 1.0, 1.1 at s = 0.5:
  //   0.4: ceil(0.8) - 1 = 0;  1.0: ceil(2) - 1 = 1;  1.1: ceil(2.2) - 1 = 2.
  // Total 4 originals + 3 inserted = 7.
  const Mission m = Mission::fromPosesAndSpeeds(
      {{0, 0, 0}, {0.4, 0, 0}, {1.4, 0, 0}, {1.4, 1.1, 0}}, {0.5, 0.5, 0.5, 0.5});
  const Mission r = resample(m, 0.5, 0.6);
  ASSERT_EQ(r.size(), 7u);
  EXPECT_NEAR(r[2].pose.x, 0.9, 1e-12);  // midpoint of the 1.0 m segment
  // 1.1 m segment split into thirds: y = 1.1/3, 2.2/3, heading +90 deg.
  EXPECT_NEAR(r[4].pose.y, 1.1 / 3.0, 1e-12);
  EXPECT_NEAR(r[5].pose.y, 2.2 / 3.0, 1e-12);
  EXPECT_NEAR(r[4].pose.theta, M_PI / 2.0, 1e-12);
}

TEST(Resample, DiagonalSegmentInterpolatesBothCoordinates) {
  // (0,0) -> (3,4), l = 5, s = 2: n = ceil(2.5) - 1 = 2 points at 1/3 and 2/3: (1, 4/3), (2, 8/3).
  const Mission r =
      resample(Mission::fromPosesAndSpeeds({{0, 0, 0}, {3, 4, 0}}, {0.6, 0.0}), 2.0, 0.6);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_NEAR(r[1].pose.x, 1.0, 1e-12);
  EXPECT_NEAR(r[1].pose.y, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(r[2].pose.x, 2.0, 1e-12);
  // Speeds 0.6 -> 0 linearly: 0.4, 0.2; the pause stays a pause.
  EXPECT_NEAR(r[1].speed, 0.4, 1e-12);
  EXPECT_NEAR(r[2].speed, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(r[3].speed, 0.0);
}

TEST(Resample, PointsBetweenTwoPausesAreNotPauses) {
  const Mission r =
      resample(Mission::fromPosesAndSpeeds({{0, 0, 0}, {1, 0, 0}}, {0.0, 0.0}), 0.5, 0.35);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r[1].speed, 0.35);
}

TEST(Resample, RejectsBadSpacing) {
  const Mission m = Mission::fromPosesAndSpeeds({{0, 0, 0}, {1, 0, 0}}, {0.5, 0.5});
  expectInvalid([&] { resample(m, 0.0, 0.6); }, "spacing");
  expectInvalid([&] { resample(m, std::nan(""), 0.6); }, "spacing");
  expectInvalid([&] { resample(m, 0.5, 0.0); }, "between_pauses_speed");
  const Mission far = Mission::fromPosesAndSpeeds({{0, 0, 0}, {1e6, 0, 0}}, {0.5, 0.5});
  expectInvalid([&] { resample(far, 0.01, 0.6); }, "exceed");
}

TEST(TimedPath, SpeedIsDistanceOverTime) {
  // Segments: 1 m in 2 s (0.5 m/s), then 1.5 m in 1 s (1.5 m/s).
  const Mission m =
      missionFromTimedPath({{{0, 0, 0}, 10.0}, {{1, 0, 0}, 12.0}, {{1, 1.5, 0}, 13.0}});
  ASSERT_EQ(m.size(), 3u);
  EXPECT_DOUBLE_EQ(m[0].speed, 0.5);  // first waypoint takes the first segment's speed
  EXPECT_DOUBLE_EQ(m[1].speed, 0.5);
  EXPECT_DOUBLE_EQ(m[2].speed, 1.5);
}

TEST(TimedPath, StandingStillBecomesAPause) {
  // The plan stands at (1, 0) from t = 1 to t = 3, then 1 m in 0.5 s (2 m/s).
  const Mission m = missionFromTimedPath(
      {{{0, 0, 0}, 0.0}, {{1, 0, 0}, 1.0}, {{1, 0, 0}, 3.0}, {{2, 0, 0}, 3.5}});
  ASSERT_EQ(m.size(), 3u);
  EXPECT_DOUBLE_EQ(m[0].speed, 1.0);
  EXPECT_DOUBLE_EQ(m[1].speed, 0.0);
  EXPECT_DOUBLE_EQ(m[2].speed, 2.0);
}

TEST(TimedPath, StoppingTrajectoryIsOnePause) {
  const Mission m = missionFromTimedPath({{{5, 5, 1}, 0.0}, {{5, 5, 1}, 0.1}, {{5, 5, 1}, 0.2}});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0].speed, 0.0);
}

TEST(TimedPath, RejectsBadTimes) {
  expectInvalid([] { missionFromTimedPath({}); }, "no poses");
  expectInvalid(
      [] {
        missionFromTimedPath({{{0, 0, 0}, 1.0}, {{1, 0, 0}, 1.0}});
      },
      "increase strictly");
  expectInvalid([] { missionFromTimedPath({{{0, 0, 0}, std::nan("")}}); }, "non-finite");
}

TEST(Patterns, StraightAtEachSpacing) {
  // 10 m at 2.0 / 1.0 / 0.5 m: 6, 11, 21 waypoints on the x axis.
  EXPECT_EQ(straightPattern(10.0, 2.0, 0.6).size(), 6u);
  EXPECT_EQ(straightPattern(10.0, 1.0, 0.6).size(), 11u);
  const Mission dense = straightPattern(10.0, 0.5, 0.6);
  ASSERT_EQ(dense.size(), 21u);
  EXPECT_NEAR(dense[20].pose.x, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(dense[7].speed, 0.6);
}

TEST(Patterns, CurvedLiesOnItsCircle) {
  // Radius 8, arc 10 m, spacing 2: 6 waypoints, each 8 m from the centre (0, 8); the last at
  // angle 10 / 8 = 1.25 rad: (8 sin 1.25, 8 (1 - cos 1.25)), heading 1.25.
  const Mission m = curvedPattern(8.0, 10.0, 2.0, 0.6);
  ASSERT_EQ(m.size(), 6u);
  for (const Waypoint& w : m.waypoints()) {
    EXPECT_NEAR(std::hypot(w.pose.x, w.pose.y - 8.0), 8.0, 1e-9);
  }
  EXPECT_NEAR(m[5].pose.x, 8.0 * std::sin(1.25), 1e-9);
  EXPECT_NEAR(m[5].pose.y, 8.0 * (1.0 - std::cos(1.25)), 1e-9);
  EXPECT_NEAR(m[5].pose.theta, 1.25, 1e-12);
}

TEST(Patterns, ZigZagCornersAreWaypoints) {
  // 3 legs of 4 m at +-45 deg, spacing 2: 1 + 3 * 2 = 7 waypoints; corners at
  // (2.83, 2.83), (5.66, 0), last (8.49, 2.83); corner headings 0 (bisector).
  const double c = 4.0 / std::sqrt(2.0);
  const Mission m = zigzagPattern(4.0, M_PI / 4.0, 3, 2.0, 0.6);
  ASSERT_EQ(m.size(), 7u);
  EXPECT_NEAR(m[2].pose.x, c, 1e-9);
  EXPECT_NEAR(m[2].pose.y, c, 1e-9);
  EXPECT_NEAR(m[2].pose.theta, 0.0, 1e-12);
  EXPECT_NEAR(m[4].pose.x, 2.0 * c, 1e-9);
  EXPECT_NEAR(m[4].pose.y, 0.0, 1e-9);
  EXPECT_NEAR(m[6].pose.x, 3.0 * c, 1e-9);
  EXPECT_NEAR(m[6].pose.y, c, 1e-9);
  EXPECT_EQ(makePattern(Pattern::kZigZag, 0.5, 0.6).size(), 25u);  // 1 + 3 * 8
}

TEST(Patterns, NamesAndBadInput) {
  EXPECT_EQ(patternFromString("zigzag"), Pattern::kZigZag);
  EXPECT_EQ(toString(Pattern::kCurved), "curved");
  EXPECT_THROW(patternFromString("spiral"), std::invalid_argument);
  EXPECT_THROW(straightPattern(10.0, 0.0, 0.6), std::invalid_argument);
  EXPECT_THROW(zigzagPattern(4.0, M_PI / 2.0, 3, 1.0, 0.6), std::invalid_argument);
}

TEST(Route, TangentsStopsAndApproachSpeeds) {
  // Right angle at (1, 0): tangent there is the bisector of +x and +y, (1, 1)/sqrt(2).
  // Speeds 0.4, 0 (pause), 0.0 (pause), 0.5 (last): approach speeds 0.4, 0.4 (predecessor),
  // v_nom = 0.6 (predecessor also a pause), 0.5.
  const Mission m = Mission::fromPosesAndSpeeds({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 3, 0}},
                                                {0.4, 0.0, 0.0, 0.5});
  const Route r(m, 0.6, 1.0);
  EXPECT_NEAR(r.tangent(1).x, 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.tangent(1).y, 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.tangent(0).x, 1.0, 1e-12);
  EXPECT_NEAR(r.tangent(3).y, 1.0, 1e-12);
  EXPECT_FALSE(r.isStop(0));
  EXPECT_TRUE(r.isStop(1));
  EXPECT_TRUE(r.isStop(3));  // last
  EXPECT_EQ(r.nextStop(0), 1u);
  EXPECT_DOUBLE_EQ(r.remainingToStop(0), 1.0);
  EXPECT_DOUBLE_EQ(r.arcLength(3), 4.0);
  EXPECT_DOUBLE_EQ(r.approachSpeed(0), 0.4);
  EXPECT_DOUBLE_EQ(r.approachSpeed(1), 0.4);
  EXPECT_DOUBLE_EQ(r.approachSpeed(2), 0.6);
  EXPECT_DOUBLE_EQ(r.approachSpeed(3), 0.5);
}

TEST(Route, ProjectionAndLookahead) {
  // Polyline (0,0) -> (2,0) -> (2,2). Robot at (1, 0.5): closest point (1, 0) on segment 0,
  // arc 1. Lookahead L = 1.5 from (1, 0.5): on segment 0, (x-1)^2 + 0.25 = 2.25 -> x = 1 + sqrt(2)
  // = 2.414 > 2, so not on segment 0; on segment 1, (2-1)^2 + (y-0.5)^2 = 2.25 ->
  // y = 0.5 + sqrt(1.25) = 1.618.
  const Route r(Mission::fromPosesAndSpeeds({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}}, {0.5, 0.5, 0.5}),
                0.6, 1.0);
  const PolylineProjection p = r.project({1.0, 0.5}, 0, 2, 10.0);
  EXPECT_EQ(p.segment, 0u);
  EXPECT_NEAR(p.t, 0.5, 1e-12);
  EXPECT_NEAR(p.arc, 1.0, 1e-12);
  EXPECT_NEAR(p.distance, 0.5, 1e-12);
  const Vec2 g = r.lookaheadPoint(p, 2, {1.0, 0.5}, 1.5);
  EXPECT_NEAR(g.x, 2.0, 1e-12);
  EXPECT_NEAR(g.y, 0.5 + std::sqrt(1.25), 1e-12);
  // Path end inside the circle: the end point itself.
  const Vec2 end = r.lookaheadPoint(p, 2, {1.0, 0.5}, 5.0);
  EXPECT_NEAR(end.y, 2.0, 1e-12);
  // First waypoint ahead of (1, 0.5) is W_1; of a point before the start, W_0.
  EXPECT_EQ(r.firstWaypointAhead({1.0, 0.5}), 1u);
  EXPECT_EQ(r.firstWaypointAhead({-1.0, 0.0}), 0u);
  EXPECT_EQ(r.firstWaypointAhead({2.1, 1.0}), 2u);
}

}  // namespace
}  // namespace orchard_nav::controller
