// The soak program's figures (src/reliability/soak_stats.hpp) on hand-made event records:
// nearest-rank percentiles and the per-stage latency chain, expected values worked out by hand.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>

#include "soak_stats.hpp"

namespace orchard_nav::reliability {
namespace {

constexpr std::int64_t kMs = 1000000;

TEST(SoakStats, PercentileIsTheNearestRank) {
  // Sorted 1..10: p50 -> rank ceil(5) = 5 -> 5; p99 -> rank ceil(9.9) = 10 -> 10; p0 -> 1.
  const std::vector<double> v = {7, 3, 10, 1, 9, 2, 8, 4, 6, 5};
  EXPECT_EQ(percentile(v, 50), 5.0);
  EXPECT_EQ(percentile(v, 99), 10.0);
  EXPECT_EQ(percentile(v, 100), 10.0);
  EXPECT_EQ(percentile(v, 0), 1.0);
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
}

TEST(SoakStats, ChainsEachCloudToTheFirstPlanStartedAfterItAndTheNextCommand) {
  LatencyRecord r;
  // Cloud A stamped 1000 ms, out of perception at 1020; cloud B stamped 1100, never came out.
  r.clouds_published = {1000 * kMs, 1100 * kMs};
  r.obstacles = {{1000 * kMs, 1020 * kMs}};
  // A plan that started before A arrived (1010, too early even with the 3 ms tolerance), one
  // that started 2 ms before the soak node saw A (1018: the planner got it first), one later.
  r.plans = {{1010 * kMs, 1015 * kMs}, {1018 * kMs, 1024 * kMs}, {1060 * kMs, 1065 * kMs}};
  // Commands: a tick long before, one 5 ms before the soak node saw the plan (too early even
  // with the 3 ms tolerance: from the previous plan), one 1 ms before it (the controller got
  // the plan first and acted on it), one later.
  r.commands = {1000 * kMs, 1019 * kMs, 1023 * kMs, 1070 * kMs};
  const StageLatencies s = stageLatencies(r, 0, 2000 * kMs);
  EXPECT_EQ(s.published, 2u);
  EXPECT_EQ(s.dropped, 1u);
  ASSERT_EQ(s.perception.size(), 1u);
  EXPECT_DOUBLE_EQ(s.perception[0], 20.0);  // 1020 - 1000
  ASSERT_EQ(s.planner.size(), 1u);
  EXPECT_DOUBLE_EQ(s.planner[0], 4.0);  // plan 1018 received 1024, minus 1020
  ASSERT_EQ(s.controller.size(), 1u);
  EXPECT_DOUBLE_EQ(s.controller[0], -1.0);  // first command at/after 1024 - 3 is 1023
  EXPECT_DOUBLE_EQ(s.cloud_to_plan[0], 24.0);
  EXPECT_DOUBLE_EQ(s.end_to_end[0], 23.0);
}

TEST(SoakStats, CloudsOutsideTheWindowAndIncompleteChainsAreLeftOut) {
  LatencyRecord r;
  r.clouds_published = {500 * kMs, 1000 * kMs};
  r.obstacles = {{500 * kMs, 510 * kMs}, {1000 * kMs, 1010 * kMs}};
  r.plans = {{520 * kMs, 525 * kMs}};  // none after the second cloud
  r.commands = {530 * kMs};
  const StageLatencies s = stageLatencies(r, 900 * kMs, 2000 * kMs);
  EXPECT_EQ(s.published, 1u);
  EXPECT_EQ(s.dropped, 0u);
  EXPECT_EQ(s.perception.size(), 1u);  // the cloud in the window came out of perception
  EXPECT_TRUE(s.planner.empty());      // but no plan followed it
  EXPECT_TRUE(s.end_to_end.empty());
}

TEST(SoakStats, ResidentMemoryOfThisProcessIsReadFromProc) {
  const long kb = residentKilobytes(getpid());
  EXPECT_GT(kb, 100);          // a GoogleTest process holds more than 100 kB
  EXPECT_LT(kb, 1024 * 1024);  // and less than 1 GB
  EXPECT_EQ(residentKilobytes(-1), -1);
}

}  // namespace
}  // namespace orchard_nav::reliability
