// Time per simulated Ouster scan in an orchard world, single thread.
//
//   bench_sim_lidar [repetitions=20]
//
// Prints, for 64×1024 and 64×2048 scans from the alley centre of a 4-row, 60 m orchard with
// one obstacle: median / mean / min wall time per scan, the median thread CPU time (the
// figure to quote on a shared machine) and the share of beams with a return; then 64×1024
// again with foliage penetration (canopy_penetration_mean = 0.3 m).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

#include "orchard_nav/sim/lidar.hpp"
#include "sim_test_worlds.hpp"

namespace {

using orchard_nav::sim::Lidar;
using orchard_nav::sim::LidarParameters;
using orchard_nav::sim::LidarScan;
using orchard_nav::sim::World;
using Clock = std::chrono::steady_clock;

// CPU time of this thread [ms]: unlike wall time it does not grow when other processes share
// the cores.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void benchmarkScan(const World& world, int columns, int repetitions, double foliage = 0.0) {
  LidarParameters p;
  p.columns = columns;
  p.canopy_penetration_mean = foliage;
  const Lidar lidar(p);
  std::mt19937_64 rng(1);
  Eigen::Isometry3d sensor = Eigen::Isometry3d::Identity();
  sensor.translation() = Eigen::Vector3d(2.0, 0.0, world.ground().height(2.0, 0.0) + p.mount_z);

  std::vector<double> ms;
  std::vector<double> cpu_ms;
  std::size_t returns = 0;
  std::size_t beams = 0;
  for (int r = 0; r < repetitions; ++r) {
    // Move a little each time, as the robot would, so no two scans are alike.
    sensor.translation().x() += 0.06;
    const auto start = Clock::now();
    const double cpu_start = threadCpuMs();
    const LidarScan scan = lidar.scan(world, sensor, 0.1 * r, rng);
    cpu_ms.push_back(threadCpuMs() - cpu_start);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    beams = scan.ranges.size();
    returns = static_cast<std::size_t>(std::count_if(scan.ranges.begin(), scan.ranges.end(),
                                                     [](float v) { return !std::isnan(v); }));
  }
  const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
  std::printf(
      "scan %dx%-5d%s wall: median %6.2f ms, mean %6.2f ms, min %6.2f ms | thread CPU: median "
      "%6.2f ms | returns %4.1f %%\n",
      p.beams, columns, foliage > 0.0 ? " foliage" : "", median(ms), mean,
      *std::min_element(ms.begin(), ms.end()), median(cpu_ms),
      100.0 * static_cast<double>(returns) / static_cast<double>(beams));
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  const auto start = Clock::now();
  const World world(orchard_nav::sim::testing::orchardDescription(4), 1);
  const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  std::printf("world: %zu trees, %zu boxes, built in %.2f ms; %d repetitions per size\n",
              world.trees().size(), world.boxes().size(), build_ms, repetitions);
  benchmarkScan(world, 1024, repetitions);
  benchmarkScan(world, 2048, repetitions);
  benchmarkScan(world, 1024, repetitions, 0.3);
  return 0;
}
