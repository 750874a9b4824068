// The computations of the closed-loop soak (src/reliability/closed_loop.hpp), without DDS.
#include "closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard_nav::reliability {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ClosedLoopPath, HalfLoopsJoinUpAndTurnAroundTheMiddleRow) {
  const auto east = loopTrialPath(0, 0.5);
  const auto west = loopTrialPath(1, 0.5);
  ASSERT_GE(east.size(), 70u);  // 34.5 m straight + 7.07 m turn + 1.5 m stub at 0.5 m
  EXPECT_DOUBLE_EQ(east.front().x, -6.5);
  EXPECT_DOUBLE_EQ(east.front().y, 0.0);
  EXPECT_DOUBLE_EQ(east.front().yaw, 0.0);
  EXPECT_NEAR(east.back().x, 26.5, 1e-9);
  EXPECT_NEAR(east.back().y, 4.5, 1e-9);
  EXPECT_NEAR(std::abs(east.back().yaw), kPi, 1e-9);
  // The next trial starts where this one ends, and ends where trial 0 started.
  EXPECT_NEAR(west.front().x, east.back().x, 1e-9);
  EXPECT_NEAR(west.front().y, east.back().y, 1e-9);
  EXPECT_NEAR(west.back().x, -6.5, 1e-9);
  EXPECT_NEAR(west.back().y, 0.0, 1e-9);
  EXPECT_NEAR(loopTrialPath(2, 0.5).front().x, -6.5, 1e-9);
  for (const auto* path : {&east, &west}) {
    for (std::size_t i = 1; i < path->size(); ++i) {
      const auto& a = (*path)[i - 1];
      const auto& b = (*path)[i];
      const double step = std::hypot(b.x - a.x, b.y - a.y);
      EXPECT_GT(step, 0.05) << i;  // no duplicate poses
      EXPECT_LE(step, 0.5 + 1e-9) << i;
      // The yaw is the direction of travel (within the chord's half angle on the turn).
      const double travel = std::atan2(b.y - a.y, b.x - a.x);
      EXPECT_LT(std::abs(std::remainder(travel - b.yaw, 2 * kPi)), 0.15) << i;
    }
  }
  // Through the headlands, beyond the rows (trees at x in [-6, 26]): the turns reach the turn
  // centre (28 or -8) plus the 2.25 m radius, to within the sagitta of a 0.5 m chord.
  double east_max_x = -1e9, west_min_x = 1e9;
  for (const auto& p : east) east_max_x = std::max(east_max_x, p.x);
  for (const auto& p : west) west_min_x = std::min(west_min_x, p.x);
  EXPECT_NEAR(east_max_x, 30.25, 0.02);
  EXPECT_NEAR(west_min_x, -10.25, 0.02);
}

TEST(SimToWall, MapsATickToItsReceptionAndOtherStampsByTheNearestOffset) {
  SimToWall map;
  EXPECT_FALSE(map.wall(0).has_value());
  map.add(0, 1000);
  map.add(10, 1012);  // the sim fell 2 ns behind
  EXPECT_EQ(*map.wall(10), 1012);
  EXPECT_EQ(*map.wall(0), 1000);
  EXPECT_EQ(*map.wall(4), 1004);   // nearer to 0: offset 1000
  EXPECT_EQ(*map.wall(6), 1008);   // nearer to 10: offset 1002
  EXPECT_EQ(*map.wall(50), 1052);  // after the last tick
  EXPECT_EQ(*map.wall(-5), 995);   // before the first
}

TEST(ExpectedScanStamps, FillsEachGapWithTheLostPeriods) {
  EXPECT_EQ(expectedScanStamps({0, 100, 400, 500}, 100),
            (std::vector<std::int64_t>{0, 100, 200, 300, 400, 500}));
  // Jitter of a physics step does not count as a loss.
  EXPECT_EQ(expectedScanStamps({0, 110, 200}, 100), (std::vector<std::int64_t>{0, 110, 200}));
  EXPECT_TRUE(expectedScanStamps({}, 100).empty());
}

TEST(GroupEpisodes, SplitsWhereTheGapExceedsTheLimit) {
  EXPECT_EQ(groupEpisodes({1, 2, 3, 10, 11, 30}, 5), (std::vector<std::int64_t>{1, 10, 30}));
  EXPECT_EQ(groupEpisodes({1, 6}, 5), (std::vector<std::int64_t>{1}));  // exactly the gap
  EXPECT_TRUE(groupEpisodes({}, 5).empty());
}

TEST(ClosedLoopLatencies, ChainsAScanToTheFirstLaterPlanOnItsClockAndTheNextCommand) {
  constexpr std::int64_t kMs = 1000000;
  ClosedLoopRecord r;
  // Scans at sim 1000 and 1100 ms, i.e. wall 5000 and 5100 ms; a third (sim 1200) was lost.
  r.scans_expected_wall = {5000 * kMs, 5100 * kMs, 5200 * kMs};
  r.scans = {{1000 * kMs, 5000 * kMs, 5006 * kMs}, {1100 * kMs, 5100 * kMs, 5108 * kMs}};
  r.plans = {
      {990 * kMs, 5007 * kMs},   // received after scan 1 but begun before its instant: not its plan
      {1000 * kMs, 5030 * kMs},  // scan 1's plan
      {1090 * kMs, 5101 * kMs},  // received before scan 2's /obstacle_points: not its plan
      {1100 * kMs, 5140 * kMs},  // scan 2's plan
  };
  r.commands = {5031 * kMs, 5150 * kMs};
  const StageLatencies l = closedLoopLatencies(r, 4000 * kMs, 6000 * kMs);
  EXPECT_EQ(l.published, 3u);
  EXPECT_EQ(l.dropped, 1u);
  ASSERT_EQ(l.end_to_end.size(), 2u);
  EXPECT_NEAR(l.perception[0], 6.0, 1e-9);
  EXPECT_NEAR(l.planner[0], 24.0, 1e-9);     // 5030 - 5006
  EXPECT_NEAR(l.controller[0], 1.0, 1e-9);   // 5031 - 5030
  EXPECT_NEAR(l.end_to_end[0], 31.0, 1e-9);  // 5031 - 5000
  EXPECT_NEAR(l.planner[1], 32.0, 1e-9);     // 5140 - 5108
  EXPECT_NEAR(l.end_to_end[1], 50.0, 1e-9);  // 5150 - 5100
  // Outside the window: nothing.
  EXPECT_EQ(closedLoopLatencies(r, 0, 1000 * kMs).published, 0u);
}

TEST(LongestGap, CoversTheIntervalsOverlappingTheWindow) {
  const std::vector<std::int64_t> t = {0, 10, 20, 60, 70, 200};
  EXPECT_EQ(longestGap(t, 25, 65), 40);  // 20 -> 60 contains the window's start
  EXPECT_EQ(longestGap(t, 0, 15), 10);
  EXPECT_EQ(longestGap(t, 65, 80), 130);  // 70 -> 200 runs past the window's end
  EXPECT_EQ(longestGap(t, 300, 400), 0);  // after the last time: no interval overlaps
  EXPECT_EQ(longestGap({5}, 0, 10), 0);
}

}  // namespace
}  // namespace orchard_nav::reliability
