// Cost of one TrackController::update() (target <= 2 us). The controller replays the poses of a
// recorded closed loop (ideal unicycle, test/controller/unicycle.hpp) so every call sees the
// state it would see on the robot: Align/Goto transitions, waypoint switches, the lot.
//
//   bench_controller_update --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <vector>

#include "orchard_nav/controller/patterns.hpp"
#include "unicycle.hpp"

namespace {

using namespace orchard_nav;
using namespace orchard_nav::controller;

constexpr double kDt = 0.1;  // 10 Hz

struct Replay {
  Parameters params;
  Mission mission;
  std::vector<Pose2D> poses;  // one per control cycle
};

Replay record(Mode mode, const Mission& mission, double t_max) {
  Parameters p;
  p.mode = mode;
  TrackController c(p);
  c.setMission(mission, mission[0].pose, 0.0);
  const testing::Trace trace = testing::runClosedLoop(c, mission[0].pose, t_max, 1.0 / kDt, 1);
  return {p, mission, trace.poses};
}

void run(benchmark::State& state, const Replay& replay) {
  TrackController c(replay.params);
  c.setMission(replay.mission, replay.poses.front(), 0.0);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.update(replay.poses[k], kDt * static_cast<double>(k)));
    if (++k == replay.poses.size()) {
      state.PauseTiming();
      c.setMission(replay.mission, replay.poses.front(), 0.0);
      k = 0;
      state.ResumeTiming();
    }
  }
}

void BM_UpdateZigZag(benchmark::State& state) {
  static const Replay clipped =
      record(Mode::kClippedP2P, makePattern(Pattern::kZigZag, 0.5, 0.6), 200.0);
  static const Replay unclipped =
      record(Mode::kUnclippedP2P, makePattern(Pattern::kZigZag, 0.5, 0.6), 200.0);
  static const Replay pursuit =
      record(Mode::kPurePursuit, makePattern(Pattern::kZigZag, 0.5, 0.6), 200.0);
  const Replay* r[] = {&clipped, &unclipped, &pursuit};
  state.SetLabel(toString(r[state.range(0)]->params.mode));
  run(state, *r[state.range(0)]);
}
BENCHMARK(BM_UpdateZigZag)->Arg(0)->Arg(1)->Arg(2);

// A 5 km straight at 0.5 m spacing (10001 waypoints): the cost must not depend on the count.
void BM_UpdateLongMission(benchmark::State& state) {
  static const Replay clipped = record(Mode::kClippedP2P, straightPattern(5000.0, 0.5, 0.6), 200.0);
  static const Replay pursuit =
      record(Mode::kPurePursuit, straightPattern(5000.0, 0.5, 0.6), 200.0);
  const Replay& r = state.range(0) == 0 ? clipped : pursuit;
  state.SetLabel(toString(r.params.mode) + ", 10001 waypoints");
  run(state, r);
}
BENCHMARK(BM_UpdateLongMission)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
