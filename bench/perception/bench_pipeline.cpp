// Decode + obstacle pipeline on 64 x 2048 frames, either ray-cast synthetic Ouster-layout
// frames (48-byte points, NaN holes) of a sloped orchard row with a box (--source synthetic,
// the default) or ten scans of the simulator's LiDAR driving down an orchard alley (--source
// sim: the world of the closed-loop soak by default, canopies and a box on the path). Prints,
// per stage, the mean points in and out (what the stage removes) and its mean wall and thread
// CPU time, then the percentiles of the whole process() call (decode included). Thread CPU
// time leaves out the time the thread waits while other processes run (a loaded machine).
//
// Usage: bench_perception_pipeline [--frames N] [--warmup N] [--predecimation SIZE_M]
//        [--outlier-min-neighbors K] [--source synthetic|sim] [--world FILE] [--columns N]
//        (defaults 300, 20, the Parameters defaults, synthetic, the closed-loop soak's world,
//        2048; SIZE_M 0 and K 0 turn those stages off)
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "orchard_nav/perception/obstacle_pipeline.hpp"
#ifdef ORCHARD_NAV_BENCH_WITH_SIM
#include "sim_frames.hpp"
#endif
#include "synthetic_clouds.hpp"

namespace {

using namespace orchard_nav;
using namespace orchard_nav::perception;

// CPU time of this thread, ms: unlike wall time it leaves out the time the thread waits
// while other processes run, so it stays meaningful on a loaded machine.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[index];
}

struct Frame {
  PointCloudData cloud;
  PoseBuffer poses;
};

// Ten frames along the row centre, 1 m apart, the robot heading down the row.
std::vector<Frame> makeFrames(const Parameters& parameters) {
  synthetic::Scene scene;
  scene.ground_slope = 3.0 * synthetic::kPi / 180.0;
  scene.ground_noise = 0.02;
  scene.trunks = synthetic::orchardRows(4.5, 1.5, -30.0, 60.0);
  synthetic::Box box;
  box.min = Eigen::Vector3d(14.0, -0.4, scene.groundZ(14.0) - 0.1);
  box.max = Eigen::Vector3d(14.8, 0.4, scene.groundZ(14.8) + 0.8);
  scene.boxes.push_back(box);
  synthetic::ScanConfig config;  // 64 x 2048, 45 deg vertical field
  config.range_noise = 0.01;
  config.dropout = 0.01;

  std::vector<Frame> frames;
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector3d position(i * 1.0, 0.0, scene.groundZ(i * 1.0));
    const Eigen::Quaterniond orientation = quaternionFromRpy(0.0, -scene.ground_slope, 0.02 * i);
    Eigen::Isometry3d odom_from_base = Eigen::Isometry3d::Identity();
    odom_from_base.linear() = orientation.toRotationMatrix();
    odom_from_base.translation() = position;
    Eigen::Isometry3d base_from_sensor = Eigen::Isometry3d::Identity();
    base_from_sensor.translation() =
        Eigen::Vector3d(parameters.mounting.x, parameters.mounting.y, parameters.mounting.z);
    config.seed = static_cast<std::uint32_t>(i + 1);

    Frame frame;
    frame.cloud = synthetic::packOuster(
        synthetic::castScan(scene, odom_from_base * base_from_sensor, config),
        static_cast<std::uint32_t>(config.rows), static_cast<std::uint32_t>(config.cols));
    frame.cloud.stamp_sec = 100 + i;
    StampedPose pose;
    pose.stamp_ns = toNanoseconds(100 + i, 0);
    pose.position = position;
    pose.orientation = orientation;
    frame.poses.insert(pose);
    frames.push_back(std::move(frame));
  }
  return frames;
}

// Mean over the timed frames of each stage's points and times.
struct StageSums {
  StageCounts counts;
  StageDurations wall;
  StageDurations cpu;

  void add(const ProcessResult& r) {
    const StageCounts& c = r.counts;
    counts.input += c.input;
    counts.finite += c.finite;
    counts.cropped += c.cropped;
    counts.predecimated += c.predecimated;
    counts.above_ground += c.above_ground;
    counts.voxelized += c.voxelized;
    counts.without_isolated += c.without_isolated;
    counts.output += c.output;
    for (double StageDurations::*stage : kStages) {
      wall.*stage += r.durations.*stage;
      cpu.*stage += r.cpu_durations.*stage;
    }
  }

  static constexpr double StageDurations::*kStages[] = {
      &StageDurations::read_us, &StageDurations::ground_us, &StageDurations::voxel_us,
      &StageDurations::outlier_us, &StageDurations::to_odom_us};
};

void printStages(const StageSums& sum, int frames) {
  const double n = frames;
  const auto mean = [n](std::size_t total) { return static_cast<double>(total) / n; };
  const StageCounts& c = sum.counts;
  std::printf("stage                          points in -> out (mean)   wall ms   thread CPU ms\n");
  const auto row = [&](const char* name, double in, double out, double StageDurations::*stage) {
    std::printf("%-30s %9.0f -> %-9.0f      %7.3f   %7.3f\n", name, in, out,
                sum.wall.*stage / n * 1e-3, sum.cpu.*stage / n * 1e-3);
  };
  std::printf("  (decode: %.0f of %.0f finite; crop: %.0f left)\n", mean(c.finite), mean(c.input),
              mean(c.cropped));
  row("decode+crop+predecimate", mean(c.input), mean(c.predecimated), &StageDurations::read_us);
  row("ground removal", mean(c.predecimated), mean(c.above_ground), &StageDurations::ground_us);
  row("voxel grid", mean(c.above_ground), mean(c.voxelized), &StageDurations::voxel_us);
  row("isolated-return removal", mean(c.voxelized), mean(c.without_isolated),
      &StageDurations::outlier_us);
  row("cap + to odom", mean(c.without_isolated), mean(c.output), &StageDurations::to_odom_us);
}

}  // namespace

int main(int argc, char** argv) {
  int frames_to_run = 300;
  int warmup = 20;
  std::string source = "synthetic";
#ifdef ORCHARD_NAV_BENCH_WITH_SIM
  std::string world_file = ORCHARD_NAV_SOURCE_DIR "/src/reliability/closed_loop_world.yaml";
#else
  std::string world_file;
#endif
  int columns = 2048;
  Parameters parameters;  // the defaults, as in params/perception.yaml
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--frames") == 0) {
      frames_to_run = std::max(1, std::atoi(argv[i + 1]));
    } else if (std::strcmp(argv[i], "--warmup") == 0) {
      warmup = std::max(0, std::atoi(argv[i + 1]));
    } else if (std::strcmp(argv[i], "--predecimation") == 0) {
      parameters.predecimation_size = std::atof(argv[i + 1]);
    } else if (std::strcmp(argv[i], "--outlier-min-neighbors") == 0) {
      parameters.outlier_min_neighbors = std::atoi(argv[i + 1]);
    } else if (std::strcmp(argv[i], "--source") == 0) {
      source = argv[i + 1];
    } else if (std::strcmp(argv[i], "--world") == 0) {
      world_file = argv[i + 1];
    } else if (std::strcmp(argv[i], "--columns") == 0) {
      columns = std::atoi(argv[i + 1]);
    } else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }

  std::vector<Frame> frames;
  try {
    if (source == "sim") {
#ifdef ORCHARD_NAV_BENCH_WITH_SIM
      for (bench::SimFrame& f : bench::simulatedFrames(world_file, columns, 10, parameters)) {
        frames.push_back(Frame{std::move(f.cloud), std::move(f.poses)});
      }
#else
      std::fprintf(stderr, "--source sim needs the sim part (built without it)\n");
      return 2;
#endif
    } else if (source == "synthetic") {
      frames = makeFrames(parameters);
    } else {
      std::fprintf(stderr, "--source must be synthetic or sim\n");
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  ObstaclePipeline pipeline(parameters);

  std::vector<double> total_ms;
  std::vector<double> cpu_ms;
  StageSums sum;
  for (int i = 0; i < warmup + frames_to_run; ++i) {
    const Frame& frame = frames[static_cast<std::size_t>(i) % frames.size()];
    const double cpu_start = threadCpuMs();
    const auto start = std::chrono::steady_clock::now();
    const ProcessResult result = pipeline.process(frame.cloud, frame.poses);
    const auto stop = std::chrono::steady_clock::now();
    const double cpu_stop = threadCpuMs();
    if (!result.ok()) {
      std::fprintf(stderr, "frame %d failed: %s\n", i, result.message.c_str());
      return 1;
    }
    if (i < warmup) {
      continue;
    }
    total_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    cpu_ms.push_back(cpu_stop - cpu_start);
    sum.add(result);
  }

  if (source == "sim") {
    std::printf("sim LiDAR 64x%d frames on %s, %d timed after %d warm-up\n", columns,
                world_file.c_str(), frames_to_run, warmup);
  } else {
    std::printf(
        "synthetic 64x2048 Ouster-layout frames (48-byte points), %d timed after %d "
        "warm-up\n",
        frames_to_run, warmup);
  }
  printStages(sum, frames_to_run);
  std::printf("decode+pipeline thread CPU ms: p50 %.3f  p99 %.3f\n", percentile(cpu_ms, 0.5),
              percentile(cpu_ms, 0.99));
  std::printf("decode+pipeline wall ms: p50 %.3f  p90 %.3f  p99 %.3f  max %.3f\n",
              percentile(total_ms, 0.5), percentile(total_ms, 0.9), percentile(total_ms, 0.99),
              *std::max_element(total_ms.begin(), total_ms.end()));
  return 0;
}
