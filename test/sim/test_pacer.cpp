// RealTimePacer: a sim that keeps up follows real_time_factor; one that stalls or computes too
// slowly slows its world instead of catching up in bursts. A fake wall clock drives the same
// tick loop as the sim node (src/components/sim_component.cpp): a timer tick every
// tick_period, at once when the previous tick overran, each physics step costing wall time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "orchard_nav/sim/real_time_pacer.hpp"
#include "orchard_nav/sim/simulator.hpp"
#include "sim_test_worlds.hpp"

namespace orchard_nav::sim {
namespace {

struct Tick {
  double wall = 0.0;        // when the tick began
  double sim_before = 0.0;  // sim time then
  std::int64_t steps = 0;
};

struct Odometry {
  double wall = 0.0;   // when the sim published it
  double stamp = 0.0;  // its sim time
};

struct PacedRun {
  std::vector<Tick> ticks;
  std::vector<Odometry> odometry;
  double wall_end = 0.0;
};

// Wall cost [s] of the k-th physics step (k from 0); a stall is a step whose process got no CPU.
using StepCost = std::function<double(std::int64_t)>;

Simulator openField(double physics_dt) {
  SimulatorParameters p;
  p.physics_dt = physics_dt;
  p.lidar_enabled = false;
  p.localisation_rate = 50.0;
  return Simulator(testing::sceneWith({}, {}), p, 7);
}

// Runs the node's tick loop for `wall_seconds` of fake wall time.
PacedRun runTicks(RealTimePacer* pacer, Simulator* sim, double wall_seconds, const StepCost& cost) {
  PacedRun run;
  const PacingParameters& p = pacer->parameters();
  double wall = 0.0;
  double next_tick = 0.0;
  std::int64_t step_index = 0;
  while (wall < wall_seconds) {
    wall = std::max(wall, next_tick);
    next_tick = wall + p.tick_period;
    Tick tick{wall, sim->time(), pacer->stepsDue(wall, sim->time())};
    for (std::int64_t i = 0; i < tick.steps; ++i) {
      sim->step({0.5, 0.0}, p.physics_dt);
      wall += cost(step_index++);
      if (const auto m = sim->takeMeasurement()) run.odometry.push_back({wall, m->stamp});
    }
    run.ticks.push_back(tick);
  }
  run.wall_end = wall;
  return run;
}

PacingParameters realTime() {
  PacingParameters p;
  p.real_time_factor = 1.0;
  p.physics_dt = 0.01;
  p.tick_period = 0.01;
  p.max_catch_up = 0.01;
  return p;
}

std::int64_t maxSteps(const PacedRun& run) {
  std::int64_t most = 0;
  for (const Tick& t : run.ticks) most = std::max(most, t.steps);
  return most;
}

// Sim time published in any wall window [a, a + w] never exceeds rtf · w plus the lag bound
// (plus the step in flight at either end): no burst.
void expectNoBurst(const PacedRun& run, double real_time_factor, double lag_bound,
                   double physics_dt) {
  for (std::size_t i = 0; i < run.odometry.size(); ++i) {
    for (std::size_t j = i + 1; j < run.odometry.size(); ++j) {
      const double wall = run.odometry[j].wall - run.odometry[i].wall;
      const double sim = run.odometry[j].stamp - run.odometry[i].stamp;
      ASSERT_LE(sim, real_time_factor * wall + lag_bound + physics_dt + 1e-9)
          << "odometry " << i << " → " << j << ": " << sim << " s of sim time in " << wall
          << " s of wall time";
      if (wall > 1.0) break;
    }
  }
}

TEST(RealTimePacer, FirstCallAnchorsAndTakesNoStep) {
  RealTimePacer pacer(realTime());
  EXPECT_EQ(pacer.stepsDue(100.0, 3.0), 0);
  EXPECT_EQ(pacer.stepsDue(100.01, 3.0), 1);
  EXPECT_EQ(pacer.maxStepsPerTick(), 2);
}

TEST(RealTimePacer, AFastSimKeepsRealTimeWithOneStepPerTick) {
  RealTimePacer pacer(realTime());
  Simulator sim = openField(0.01);
  const PacedRun run = runTicks(&pacer, &sim, 10.0, [](std::int64_t) { return 0.0005; });
  EXPECT_NEAR(sim.time(), run.wall_end, 0.011);
  EXPECT_EQ(pacer.forgivenSeconds(), 0.0);
  EXPECT_EQ(maxSteps(run), 1);
  // 50 Hz odometry, evenly spaced in sim time, each published within a tick of its stamp.
  ASSERT_GT(run.odometry.size(), 490u);
  for (std::size_t i = 1; i < run.odometry.size(); ++i) {
    EXPECT_NEAR(run.odometry[i].stamp - run.odometry[i - 1].stamp, 0.02, 1e-9);
    EXPECT_NEAR(run.odometry[i].wall, run.odometry[i].stamp, 0.011) << "sample " << i;
  }
}

TEST(RealTimePacer, TimerJitterWithinTheCatchUpIsMadeUpWithoutLoss) {
  RealTimePacer pacer(realTime());
  double sim = 0.0;
  pacer.stepsDue(0.0, sim);
  // Ticks alternately 4 ms late and on time: the schedule is kept, nothing forgiven.
  for (int k = 1; k <= 1000; ++k) {
    const double wall = 0.01 * k + (k % 2 == 1 ? 0.004 : 0.0);
    sim += 0.01 * static_cast<double>(pacer.stepsDue(wall, sim));
    EXPECT_NEAR(sim, 0.01 * k, 0.0101) << "tick " << k;
  }
  EXPECT_EQ(pacer.forgivenSeconds(), 0.0);
}

TEST(RealTimePacer, AfterAStallTheWorldSlowsInsteadOfBursting) {
  for (const double stall : {0.124, 0.3, 2.0}) {
    SCOPED_TRACE("stall of " + std::to_string(stall) + " s");
    RealTimePacer pacer(realTime());
    Simulator sim = openField(0.01);
    // Step 500 (sim time 5 s) stalls: the process got no CPU for `stall` seconds.
    const PacedRun run =
        runTicks(&pacer, &sim, 10.0, [stall](std::int64_t k) { return k == 500 ? stall : 0.0005; });
    // At most one step more than a normal tick, in the tick after the stall only.
    EXPECT_EQ(maxSteps(run), 2);
    int bigger_ticks = 0;
    for (const Tick& t : run.ticks) bigger_ticks += t.steps > 1 ? 1 : 0;
    EXPECT_LE(bigger_ticks, 1);
    // The stall is lost, minus the one step made up: sim time advanced by what was computed.
    EXPECT_NEAR(pacer.forgivenSeconds(), stall - 0.01, 0.011);
    EXPECT_NEAR(sim.time(), run.wall_end - stall + 0.01, 0.011);
    expectNoBurst(run, 1.0, 0.02, 0.01);
    // Odometry stays every 0.02 s of sim time (no sample lost or doubled) and, after the stall,
    // at least 0.01 s of wall time apart.
    for (std::size_t i = 1; i < run.odometry.size(); ++i) {
      ASSERT_NEAR(run.odometry[i].stamp - run.odometry[i - 1].stamp, 0.02, 1e-9);
      ASSERT_GE(run.odometry[i].wall - run.odometry[i - 1].wall, 0.01 - 1e-9) << "sample " << i;
    }
  }
}

TEST(RealTimePacer, ASimTooSlowForItsFactorRunsAtTheRateItComputes) {
  RealTimePacer pacer(realTime());
  Simulator sim = openField(0.01);
  // Every 10th step costs 40 ms (a LiDAR scan ray cast on a loaded machine): 1 s of sim time
  // needs 1.3 s of wall time.
  const PacedRun run =
      runTicks(&pacer, &sim, 20.0, [](std::int64_t k) { return k % 10 == 0 ? 0.04 : 0.0; });
  EXPECT_LE(maxSteps(run), 2);
  EXPECT_GT(pacer.forgivenSeconds(), 3.0);
  EXPECT_LT(sim.time(), 0.85 * run.wall_end);
  // Conservation: what the schedule asked for is what was computed, forgiven or still owed.
  EXPECT_NEAR(sim.time() + pacer.forgivenSeconds(), run.wall_end, 0.02 + 0.011);
  expectNoBurst(run, 1.0, 0.02, 0.01);
}

TEST(RealTimePacer, FasterThanRealTimeIsBoundedPerTickToo) {
  PacingParameters p = realTime();
  p.real_time_factor = 20.0;
  p.tick_period = 0.001;  // the node's shortest timer period
  RealTimePacer pacer(p);
  EXPECT_EQ(pacer.maxStepsPerTick(), 3);  // 20 × 1 ms + 10 ms of catch-up = 3 steps
  Simulator sim = openField(0.01);
  const PacedRun run =
      runTicks(&pacer, &sim, 5.0, [](std::int64_t k) { return k == 3000 ? 0.5 : 0.00001; });
  EXPECT_LE(maxSteps(run), 3);
  EXPECT_NEAR(pacer.forgivenSeconds(), 20.0 * 0.5 - 0.01, 0.03);
  EXPECT_NEAR(sim.time(), 20.0 * (run.wall_end - 0.5) + 0.01, 0.03);
  expectNoBurst(run, 20.0, 0.03, 0.01);
}

TEST(RealTimePacer, MaxTickAdvanceCapsAVeryFastFactor) {
  PacingParameters p = realTime();
  p.real_time_factor = 100.0;
  p.tick_period = 0.001;
  p.max_tick_advance = 0.05;
  RealTimePacer pacer(p);
  EXPECT_EQ(pacer.maxStepsPerTick(), 5);
  pacer.stepsDue(0.0, 0.0);
  EXPECT_EQ(pacer.stepsDue(0.001, 0.0), 5);  // 0.1 s due, 0.05 s per tick at most
}

TEST(RealTimePacer, RejectsParametersOutOfRange) {
  const auto rejects = [](const std::function<void(PacingParameters&)>& change,
                          const std::string& field) {
    PacingParameters p;
    change(p);
    try {
      RealTimePacer pacer(p);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  rejects([](PacingParameters& p) { p.real_time_factor = 0.0; }, "real_time_factor");
  rejects([](PacingParameters& p) { p.physics_dt = NAN; }, "physics_dt");
  rejects([](PacingParameters& p) { p.tick_period = -1.0; }, "tick_period");
  rejects([](PacingParameters& p) { p.max_catch_up = 2.0; }, "max_catch_up");
  rejects([](PacingParameters& p) { p.max_tick_advance = 0.001; }, "max_tick_advance");
}

}  // namespace
}  // namespace orchard_nav::sim
