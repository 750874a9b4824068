#include "orchard_nav/perception/obstacle_pipeline.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstring>

#include "isolated_returns.hpp"
#include "orchard_nav/perception/ground_filter.hpp"
#include "pcl_filters.hpp"
#include "region_filters.hpp"
#include "xyz_reader.hpp"

namespace orchard_nav::perception {
namespace {

double threadCpuUs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

// Sets a stage's wall and thread CPU time to the time since the previous lap (or since
// construction).
class LapTimer {
 public:
  LapTimer(StageDurations& wall, StageDurations& cpu) : wall_(wall), cpu_(cpu) {}

  void lap(double StageDurations::*stage) {
    const auto now = std::chrono::steady_clock::now();
    const double now_cpu = threadCpuUs();
    wall_.*stage = std::chrono::duration<double, std::micro>(now - last_).count();
    cpu_.*stage = now_cpu - last_cpu_;
    last_ = now;
    last_cpu_ = now_cpu;
  }

 private:
  StageDurations& wall_;
  StageDurations& cpu_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  double last_cpu_ = threadCpuUs();
};

}  // namespace

struct ObstaclePipeline::Impl {
  explicit Impl(const Parameters& p)
      : crop(detail::mountingTransform(p.mounting), p.min_range, p.crop, p.self_filter),
        ground(p.ground, p.crop),
        voxel_grid(p.voxel_size),
        isolated(p.outlier_radius, p.outlier_min_neighbors) {}

  detail::BaseLinkCrop crop;
  GroundFilter ground;
  detail::PclFilters voxel_grid;
  detail::IsolatedReturnFilter isolated;
  std::vector<Point3f> read_buffer;  // the read pass's output, as large as the largest cloud
  std::vector<Point3f> base_link;    // reused between clouds: no allocation once warm
};

const char* toString(ProcessError error) {
  switch (error) {
    case ProcessError::kNone:
      return "none";
    case ProcessError::kNoPose:
      return "no_pose";
    case ProcessError::kMalformedCloud:
      return "malformed_cloud";
    case ProcessError::kWrongFrame:
      return "wrong_frame";
  }
  return "unknown";
}

ObstaclePipeline::ObstaclePipeline(const Parameters& parameters) : parameters_(parameters) {
  parameters_.validate();
  impl_ = std::make_unique<Impl>(parameters_);
}

ObstaclePipeline::~ObstaclePipeline() = default;

ProcessResult ObstaclePipeline::process(const PointCloudData& cloud, const PoseBuffer& poses) {
  return process(cloud, pointBytes(cloud), poses);
}

ProcessResult ObstaclePipeline::process(const PointCloudData& cloud, PointBytes bytes,
                                        const PoseBuffer& poses) {
  ProcessResult result;
  LapTimer timer(result.durations, result.cpu_durations);
  StageCounts& counts = result.counts;
  result.stamp_ns = toNanoseconds(cloud.stamp_sec, cloud.stamp_nanosec);
  counts.input = static_cast<std::size_t>(static_cast<std::uint64_t>(cloud.width) *
                                          static_cast<std::uint64_t>(cloud.height));

  if (!parameters_.sensor_frame.empty() && cloud.frame_id != parameters_.sensor_frame) {
    result.error = ProcessError::kWrongFrame;
    result.message = "cloud frame_id '" + cloud.frame_id +
                     "' is not the configured sensor_frame '" + parameters_.sensor_frame + "'";
    return result;
  }
  const auto tolerance_ns =
      static_cast<std::int64_t>(std::llround(parameters_.pose_tolerance_s * 1e9));
  const PoseLookup pose = poses.lookup(result.stamp_ns, tolerance_ns);
  timer.lap(&StageDurations::pose_lookup_us);
  if (!pose.ok()) {
    result.error = ProcessError::kNoPose;
    result.pose_error = pose.error;
    result.message = pose.message;
    return result;
  }

  // Stages 2-4 in one pass over the cloud, as each point is read: the 6 MB of a 64 x 2048
  // Ouster frame are read once and only the thinned points are written.
  detail::XyzLayout layout;
  result.decode_error =
      detail::validateAndFindXyz(cloud, bytes, parameters_.decode, layout, &result.message);
  if (result.decode_error != DecodeError::kNone) {
    result.error = ProcessError::kMalformedCloud;
    return result;
  }
  // Locals, not members: the compiler keeps them in registers, where members would be
  // reloaded after every store of a point (it cannot prove the stores do not alias them).
  const detail::BaseLinkCrop crop = impl_->crop;
  detail::ScanLineThinner thinner(parameters_.predecimation_size);
  std::vector<Point3f>& kept_buffer = impl_->read_buffer;
  if (kept_buffer.size() < counts.input) {
    kept_buffer.resize(counts.input);  // grows once: then no allocation or initialisation
  }
  Point3f* kept = kept_buffer.data();
  std::size_t num_kept = 0;
  std::size_t num_cropped = 0;
  Point3f q;
  const std::size_t non_finite =
      detail::forEachFiniteXyz(cloud, bytes, layout, [&](const Point3f& p) {
        if (crop.accept(p, q)) {
          ++num_cropped;
          if (thinner.keep(q)) {
            kept[num_kept++] = q;
          }
        }
      });
  std::vector<Point3f>& points = impl_->base_link;
  points.assign(kept, kept + num_kept);
  counts.cropped = num_cropped;
  counts.finite = counts.input - non_finite;
  counts.predecimated = points.size();
  timer.lap(&StageDurations::read_us);
  impl_->ground.removeGround(points);
  counts.above_ground = points.size();
  timer.lap(&StageDurations::ground_us);
  impl_->voxel_grid.voxelize(points);
  counts.voxelized = points.size();
  timer.lap(&StageDurations::voxel_us);
  impl_->isolated.apply(points);
  counts.without_isolated = points.size();
  timer.lap(&StageDurations::outlier_us);
  detail::capPoints(points, parameters_.max_output_points);
  counts.output = points.size();
  detail::transformPoints(points, pose.pose.transform(), result.points);
  timer.lap(&StageDurations::to_odom_us);
  return result;
}

PointCloudData packXyzCloud(const std::vector<Point3f>& points, std::int64_t stamp_ns,
                            const std::string& frame_id) {
  PointCloudData cloud;
  // Floor division so that negative stamps keep nanosec in [0, 1e9).
  std::int64_t sec = stamp_ns / 1'000'000'000;
  std::int64_t nanosec = stamp_ns % 1'000'000'000;
  if (nanosec < 0) {
    nanosec += 1'000'000'000;
    --sec;
  }
  cloud.stamp_sec = static_cast<std::int32_t>(sec);
  cloud.stamp_nanosec = static_cast<std::uint32_t>(nanosec);
  cloud.frame_id = frame_id;
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(points.size());
  const char* names[3] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    PointFieldData field;
    field.name = names[i];
    field.offset = 4 * i;
    field.datatype = PointFieldData::kFloat32;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.is_bigendian = false;
  cloud.point_step = 12;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = true;
  static_assert(sizeof(Point3f) == 12, "Point3f must be three packed floats");
  cloud.data.resize(points.size() * sizeof(Point3f));
  if (!points.empty()) {
    std::memcpy(cloud.data.data(), points.data(), cloud.data.size());
  }
  return cloud;
}

}  // namespace orchard_nav::perception
