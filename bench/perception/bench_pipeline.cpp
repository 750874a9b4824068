// Decode + obstacle pipeline on ray-cast 64 x 2048 Ouster-layout frames (48-byte points, NaN
// holes) of a sloped orchard row. Prints per-stage counts, mean stage times and the
// percentiles of the whole process() call (decode included).
//
// Usage: bench_perception_pipeline [--frames N] [--warmup N] [--predecimation SIZE_M]
//        (defaults 300, 20 and the Parameters default; SIZE_M 0 turns pre-decimation off)
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "orchard_nav/perception/obstacle_pipeline.hpp"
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

}  // namespace

int main(int argc, char** argv) {
  int frames_to_run = 300;
  int warmup = 20;
  Parameters parameters;  // the defaults, as in params/perception.yaml
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--frames") == 0) {
      frames_to_run = std::max(1, std::atoi(argv[i + 1]));
    } else if (std::strcmp(argv[i], "--warmup") == 0) {
      warmup = std::max(0, std::atoi(argv[i + 1]));
    } else if (std::strcmp(argv[i], "--predecimation") == 0) {
      parameters.predecimation_size = std::atof(argv[i + 1]);
    }
  }

  const std::vector<Frame> frames = makeFrames(parameters);
  ObstaclePipeline pipeline(parameters);

  std::vector<double> total_ms;
  std::vector<double> cpu_ms;
  std::vector<double> decode_ms;
  StageDurations sum;
  StageCounts last;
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
    decode_ms.push_back(result.durations.decode_us * 1e-3);
    const StageDurations& d = result.durations;
    sum.decode_us += d.decode_us;
    sum.crop_us += d.crop_us;
    sum.predecimate_us += d.predecimate_us;
    sum.ground_us += d.ground_us;
    sum.voxel_us += d.voxel_us;
    sum.outlier_us += d.outlier_us;
    sum.to_odom_us += d.to_odom_us;
    last = result.counts;
  }

  const double n = static_cast<double>(frames_to_run);
  std::printf("64x2048 Ouster-layout frames (48-byte points), %d timed after %d warm-up\n",
              frames_to_run, warmup);
  std::printf(
      "counts (last frame): input %zu, finite %zu, cropped %zu, predecimated %zu, "
      "above_ground %zu, voxelized %zu, without_isolated %zu, output %zu\n",
      last.input, last.finite, last.cropped, last.predecimated, last.above_ground, last.voxelized,
      last.without_isolated, last.output);
  std::printf(
      "mean stage ms: decode %.3f, crop %.3f, predecimate %.3f, ground %.3f, voxel %.3f, "
      "outlier %.3f, to_odom %.3f\n",
      sum.decode_us / n * 1e-3, sum.crop_us / n * 1e-3, sum.predecimate_us / n * 1e-3,
      sum.ground_us / n * 1e-3, sum.voxel_us / n * 1e-3, sum.outlier_us / n * 1e-3,
      sum.to_odom_us / n * 1e-3);
  std::printf("decode only     ms: p50 %.3f  p99 %.3f\n", percentile(decode_ms, 0.5),
              percentile(decode_ms, 0.99));
  std::printf("decode+pipeline thread CPU ms: p50 %.3f  p99 %.3f\n", percentile(cpu_ms, 0.5),
              percentile(cpu_ms, 0.99));
  std::printf("decode+pipeline wall ms: p50 %.3f  p90 %.3f  p99 %.3f  max %.3f\n",
              percentile(total_ms, 0.5), percentile(total_ms, 0.9), percentile(total_ms, 0.99),
              *std::max_element(total_ms.begin(), total_ms.end()));
  return 0;
}
