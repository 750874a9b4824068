// Replanning cost of LocalPlanner on Smooth-Planner's orchard scene (4.5 m row, trees every 1.5 m,
// one obstacle on the path): the robot drives the plan closed loop at 10 Hz and every cycle is one
// benchmark iteration. Reported as counters (microseconds): p50/p99 of the whole replan, of the
// front-end (everything but L-BFGS) and of the optimisation, all wall time; p50/p99 of the thread's
// CPU time per replan (wall time minus preemption on a shared machine); mean L-BFGS iterations and
// evaluations; cold against hot start; growth with horizon length and cloud size.
//
//   bench_planner_replan --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "orchard_nav/planner/local_planner.hpp"
#include "scenes.hpp"

namespace orchard_nav::planner {
namespace {

/// The requests of one closed-loop drive past the obstacle (perfect tracking of each plan).
std::vector<PlanningRequest> driveSequence(const Parameters& params, const scenes::Scene& scene) {
  LocalPlanner planner(params);
  std::vector<PlanningRequest> out;
  Pose2D pose{0.0, 0.0, 0.0};
  double speed = 0.6;
  double time = 0.0;
  while (pose.x < 12.0 && time < 60.0) {
    PlanningRequest req = scenes::makeRequest(scene, pose.x, pose.y, pose.theta, speed, time);
    const PlanningResult r = planner.plan(req);
    out.push_back(std::move(req));
    if (!r.ok()) break;
    const Eigen::Vector2d p = r.trajectory->value(0.1);
    const Eigen::Vector2d v = r.trajectory->derivative(0.1, 1);
    pose = {p.x(), p.y(), std::atan2(v.y(), v.x())};
    speed = v.norm();
    time += 0.1;
  }
  return out;
}

/// CPU time of this thread [us]: unlike wall time it excludes preemption by other processes.
double threadCpuMicros() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[k];
}

void runReplan(benchmark::State& state, const Parameters& params, const scenes::Scene& scene,
               bool hot) {
  const std::vector<PlanningRequest> sequence = driveSequence(params, scene);
  LocalPlanner planner(params);
  std::vector<double> total, front, opt, cpu;
  double iterations = 0.0, evaluations = 0.0, failures = 0.0, points = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (!hot) planner.resetHotStart();
    const double c0 = threadCpuMicros();
    const PlanningResult r = planner.plan(sequence[k]);
    cpu.push_back(threadCpuMicros() - c0);
    benchmark::DoNotOptimize(r.samples.data());
    k = (k + 1) % sequence.size();
    total.push_back(r.stats.total_time * 1e6);
    front.push_back(r.stats.front_end_time * 1e6);
    opt.push_back(r.stats.optimization_time * 1e6);
    iterations += r.stats.iterations;
    evaluations += r.stats.evaluations;
    failures += r.ok() ? 0.0 : 1.0;
    points += r.stats.obstacle_points;
  }
  const double n = static_cast<double>(total.size());
  state.counters["p50_us"] = percentile(total, 0.50);
  state.counters["p99_us"] = percentile(total, 0.99);
  state.counters["cpu_p50_us"] = percentile(cpu, 0.50);
  state.counters["cpu_p99_us"] = percentile(cpu, 0.99);
  state.counters["fe_p50_us"] = percentile(front, 0.50);
  state.counters["fe_p99_us"] = percentile(front, 0.99);
  state.counters["opt_p50_us"] = percentile(opt, 0.50);
  state.counters["opt_p99_us"] = percentile(opt, 0.99);
  state.counters["iters"] = iterations / n;
  state.counters["evals"] = evaluations / n;
  state.counters["fail_rate"] = failures / n;
  state.counters["cloud_pts"] = points / n;
}

void BM_ReplanHot(benchmark::State& state) {
  runReplan(state, Parameters{}, scenes::rowWithObstacle(6.0), true);
}
void BM_ReplanCold(benchmark::State& state) {
  runReplan(state, Parameters{}, scenes::rowWithObstacle(6.0), false);
}
void BM_ReplanHorizon(benchmark::State& state) {
  Parameters params;
  params.horizon = static_cast<double>(state.range(0));
  runReplan(state, params, scenes::rowWithObstacle(6.0), true);
}
void BM_ReplanCloudSize(benchmark::State& state) {
  // Points per trunk ring (5 rings per trunk); the obstacle gets twice as many.
  runReplan(state, Parameters{}, scenes::rowWithObstacle(6.0, static_cast<int>(state.range(0))),
            true);
}

BENCHMARK(BM_ReplanHot)->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReplanCold)->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReplanHorizon)
    ->Arg(4)
    ->Arg(8)
    ->Arg(12)
    ->Arg(16)
    ->Iterations(1000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReplanCloudSize)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Iterations(1000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace orchard_nav::planner

BENCHMARK_MAIN();
