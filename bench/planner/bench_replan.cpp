// Replanning cost of LocalPlanner on Smooth-Planner's orchard scene (4.5 m row, trees every 1.5 m,
// one obstacle on the path): the robot drives the plan closed loop at 10 Hz, every cycle is one
// cloud (the scene's, fused into the map from the sensor at the robot) and one replan, and is one
// benchmark iteration. Reported as counters (microseconds): p50/p99 of the replan (plan() alone,
// querying the map), of the front-end (everything but L-BFGS) and of the optimisation, all wall
// time; p50/p99 of the thread's CPU time per replan (wall time minus preemption on a shared
// machine); p50/p99 of the map update per cloud (fusion, k-d tree, A* occupancy), wall and
// thread CPU time; the cloud's and the map's point counts; mean L-BFGS iterations and evaluations,
// A* searches, kept guides, expansions and retries per replan; plan quality (the smallest clearance
// to the cloud over all plans, the mean of each plan's peak curvature and its length); cold against
// hot start; growth with horizon length and cloud size.
//
//   bench_planner_replan --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "orchard_nav/planner/local_planner.hpp"
#include "scenes.hpp"

namespace orchard_nav::planner {
namespace {

/// One cycle of the drive: the robot's request (no points: the planner reads its map) and the
/// sensor origin from which the scene's cloud is fused before it.
struct Cycle {
  PlanningRequest request;
  Eigen::Vector3d sensor;
};

PlanningRequest requestAt(const scenes::Scene& scene, const Pose2D& pose, double speed,
                          double time) {
  PlanningRequest r = scenes::makeRequest(scene, pose.x, pose.y, pose.theta, speed, time);
  r.obstacle_points.clear();
  return r;
}

/// The cycles of one closed-loop drive past the obstacle (perfect tracking of each plan).
std::vector<Cycle> driveSequence(const Parameters& params, const scenes::Scene& scene) {
  LocalPlanner planner(params);
  std::vector<Cycle> out;
  Pose2D pose{0.0, 0.0, 0.0};
  double speed = 0.6;
  double time = 0.0;
  while (pose.x < 12.0 && time < 60.0) {
    Cycle cycle{requestAt(scene, pose, speed, time), params.sensorOrigin(pose)};
    planner.updateMap(scene.cloud, cycle.sensor);
    const PlanningResult r = planner.plan(cycle.request);
    out.push_back(std::move(cycle));
    if (!r.ok()) break;
    const Eigen::Vector2d p = r.trajectory->value(0.1);
    const Eigen::Vector2d v = r.trajectory->derivative(0.1, 1);
    pose = {p.x(), p.y(), std::atan2(v.y(), v.x())};
    speed = v.norm();
    time += 0.1;
  }
  return out;
}

/// Plan quality: smallest clearance to the cloud, peak curvature, length (sampled every 0.02 s).
struct Quality {
  double clearance = INFINITY;
  double peak_curvature = 0.0;
  double length = 0.0;
};

Quality qualityOf(const UniformBSpline& curve, const ObstacleIndex& cloud) {
  Quality q;
  Eigen::Vector2d last = curve.value(0.0);
  for (double t = 0.0; t <= curve.duration(); t += 0.02) {
    const Eigen::Vector2d p = curve.value(t);
    const Eigen::Vector2d v = curve.derivative(t, 1), a = curve.derivative(t, 2);
    q.clearance = std::min(q.clearance, cloud.nearestDistance(p));
    const double speed = v.norm();
    if (speed > 0.05) {
      q.peak_curvature = std::max(
          q.peak_curvature, std::abs(v.x() * a.y() - v.y() * a.x()) / (speed * speed * speed));
    }
    q.length += (p - last).norm();
    last = p;
  }
  return q;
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
  const std::vector<Cycle> sequence = driveSequence(params, scene);
  std::vector<Eigen::Vector2d> planar;
  for (const auto& p : scene.cloud) planar.emplace_back(p.x(), p.y());
  ObstacleIndex cloud_index;
  cloud_index.build(planar);
  LocalPlanner planner(params);
  std::vector<double> total, front, opt, cpu, map, map_cpu;
  double iterations = 0.0, evaluations = 0.0, failures = 0.0, points = 0.0;
  double searches = 0.0, reused = 0.0, expansions = 0.0, retries = 0.0;
  double min_clearance = INFINITY, curvature = 0.0, length = 0.0, plans = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (!hot) planner.resetHotStart();
    const Cycle& cycle = sequence[k];
    const auto m0 = std::chrono::steady_clock::now();
    const double mc0 = threadCpuMicros();
    planner.updateMap(scene.cloud, cycle.sensor);
    map_cpu.push_back(threadCpuMicros() - mc0);
    map.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - m0).count());
    const double c0 = threadCpuMicros();
    const PlanningResult r = planner.plan(cycle.request);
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
    searches += r.stats.astar_searches;
    reused += r.stats.guides_reused;
    expansions += r.stats.astar_expansions;
    retries += r.stats.retries;
    if (r.ok()) {
      state.PauseTiming();
      const Quality q = qualityOf(*r.trajectory, cloud_index);
      state.ResumeTiming();
      min_clearance = std::min(min_clearance, q.clearance);
      curvature += q.peak_curvature;
      length += q.length;
      plans += 1.0;
    }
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
  state.counters["map_p50_us"] = percentile(map, 0.50);
  state.counters["map_p99_us"] = percentile(map, 0.99);
  state.counters["map_cpu_p50_us"] = percentile(map_cpu, 0.50);
  state.counters["map_cpu_p99_us"] = percentile(map_cpu, 0.99);
  state.counters["iters"] = iterations / n;
  state.counters["evals"] = evaluations / n;
  state.counters["fail_rate"] = failures / n;
  state.counters["astar"] = searches / n;
  state.counters["reused"] = reused / n;
  state.counters["expanded"] = expansions / n;
  state.counters["retries"] = retries / n;
  state.counters["map_pts"] = points / n;
  state.counters["cloud_pts"] = static_cast<double>(scene.cloud.size());
  state.counters["clear_min"] = min_clearance;
  state.counters["curv_mean"] = plans > 0.0 ? curvature / plans : 0.0;
  state.counters["len_mean"] = plans > 0.0 ? length / plans : 0.0;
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
  params.map_window_radius = params.horizon + params.window_margin + 1.0;
  runReplan(state, params, scenes::rowWithObstacle(6.0), true);
}
void BM_ReplanCloudSize(benchmark::State& state) {
  // Points per trunk ring (5 rings per trunk); the obstacle gets twice as many.
  runReplan(state, Parameters{}, scenes::rowWithObstacle(6.0, static_cast<int>(state.range(0))),
            true);
}

void BM_ReplanStoppingRule(benchmark::State& state) {
  // L-BFGS stops when ||grad J|| <= 10^-k max(1, ||x||) or the cost fell by less than 10^-k
  // over 3 iterations: iterations against plan quality.
  Parameters params;
  params.gradient_tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  params.relative_cost_tolerance = params.gradient_tolerance;
  runReplan(state, params, scenes::rowWithObstacle(6.0), true);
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
BENCHMARK(BM_ReplanStoppingRule)->DenseRange(2, 6)->Iterations(1000)->Unit(benchmark::kMicrosecond);
// 3..40 points per ring: clouds of 0.96k, 2.6k, 5.1k (the benchmark's), 10k and 12.8k points.
BENCHMARK(BM_ReplanCloudSize)
    ->Arg(3)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Arg(40)
    ->Iterations(1000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace orchard_nav::planner

BENCHMARK_MAIN();
