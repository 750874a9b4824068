// InputFreshness: a real loss is declared at timeout (+ one watchdog period) after the last
// sample; a sample late because the consumer itself was stalled gets at most one stream period.
#include "orchard_nav/components/input_freshness.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace orchard_nav::components {
namespace {

constexpr double kWatchdog = 0.02;
constexpr double kTimeout = 0.2;

// A 10 Hz stream received until `until` while the watchdog runs every 20 ms; returns the node
// time of the last sample.
double stream10Hz(InputFreshness* f, double until) {
  double last = 0.0;
  for (int k = 0; 0.02 * k <= until + 1e-9; ++k) {
    const double t = 0.02 * k;
    if (k % 5 == 0) {
      f->received(t);
      last = t;
    }
    f->noteRunning(t);
  }
  return last;
}

// The first watchdog run at which the input is lost, running every 20 ms after `from`.
double lostAt(InputFreshness* f, double from) {
  for (double t = from + kWatchdog; t < from + 10.0; t += kWatchdog) {
    f->noteRunning(t);
    if (f->stale(t, kTimeout)) return t;
  }
  return -1.0;
}

TEST(InputFreshness, NothingReceivedIsStale) {
  InputFreshness f(kWatchdog);
  EXPECT_TRUE(f.stale(0.0, kTimeout));
  EXPECT_FALSE(f.everReceived());
}

TEST(InputFreshness, MeasuresTheStreamPeriod) {
  InputFreshness f(kWatchdog);
  stream10Hz(&f, 3.0);
  EXPECT_NEAR(f.measuredPeriod(), 0.1, 1e-9);
  EXPECT_EQ(f.ownStall(), 0.0);
  EXPECT_EQ(f.grace(), 0.0);
}

TEST(InputFreshness, ARealLossIsDeclaredAtTheTimeoutWhenTheNodeRuns) {
  InputFreshness f(kWatchdog);
  const double last = stream10Hz(&f, 3.0);  // the producer is killed after this sample
  const double lost = lostAt(&f, 3.0);
  EXPECT_GT(lost - last, kTimeout);
  EXPECT_LE(lost - last, kTimeout + kWatchdog + 1e-9);
}

TEST(InputFreshness, ASampleLateByTheConsumersOwnStallIsNoLoss) {
  InputFreshness f(kWatchdog);
  const double last = stream10Hz(&f, 3.0);
  // The consumer does not run from 3.0 to 3.15 (starved), and the producer, starved alike,
  // sends its next sample at 3.26 instead of 3.1: 0.26 s after the last, past the timeout.
  f.noteRunning(3.15);
  EXPECT_NEAR(f.ownStall(), 0.13, 1e-9);
  EXPECT_NEAR(f.grace(), 0.1, 1e-9);  // capped at the stream period
  for (double t = 3.17; t < 3.26; t += kWatchdog) {
    f.noteRunning(t);
    EXPECT_FALSE(f.stale(t, kTimeout)) << "at " << t;
  }
  f.received(3.26);
  EXPECT_FALSE(f.stale(3.26, kTimeout));
  EXPECT_EQ(f.grace(), 0.0);  // a receipt ends the stall's credit
  EXPECT_GT(3.26 - last, kTimeout);
}

TEST(InputFreshness, ALossDuringAStallIsDeclaredAtMostOnePeriodLater) {
  InputFreshness f(kWatchdog);
  const double last = stream10Hz(&f, 3.0);
  f.noteRunning(3.5);  // stalled for half a second; the producer never comes back
  EXPECT_TRUE(f.stale(3.5, kTimeout));
  EXPECT_LE(f.staleAt(kTimeout) - last, kTimeout + 0.1 + 1e-9);
}

TEST(InputFreshness, AStallTheSampleEndedEarnsNoCredit) {
  InputFreshness f(kWatchdog);
  stream10Hz(&f, 3.0);
  // Stalled from 3.0 to 3.2; the sample of 3.1 waited in the reader and is taken first when
  // the executor resumes, before the watchdog runs.
  f.received(3.2);
  f.noteRunning(3.2);
  EXPECT_EQ(f.ownStall(), 0.0);
  const double lost = lostAt(&f, 3.2);
  EXPECT_GT(lost - 3.2, kTimeout);
  EXPECT_LE(lost - 3.2, kTimeout + kWatchdog + 1e-9);
}

TEST(InputFreshness, RejectsABadWatchdogPeriod) {
  EXPECT_THROW(InputFreshness(0.0), std::invalid_argument);
  EXPECT_THROW(InputFreshness(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::components
