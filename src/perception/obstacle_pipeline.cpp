#include "orchard_nav/perception/obstacle_pipeline.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include "orchard_nav/perception/ground_filter.hpp"
#include "pcl_filters.hpp"
#include "region_filters.hpp"

namespace orchard_nav::perception {
namespace {

// Microseconds since the previous call (starts at construction).
class LapTimer {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double us = std::chrono::duration<double, std::micro>(now - last_).count();
    last_ = now;
    return us;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

struct ObstaclePipeline::Impl {
  explicit Impl(const Parameters& p)
      : mounting(detail::mountingTransform(p.mounting)),
        ground(p.ground, p.crop),
        pcl(p.voxel_size, p.outlier_radius, p.outlier_min_neighbors) {}

  Eigen::Isometry3d mounting;
  GroundFilter ground;
  detail::PclFilters pcl;
  DecodeResult decoded;            // reused between clouds: no allocation once warm
  std::vector<Point3f> base_link;  // reused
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
  LapTimer timer;
  ProcessResult result;
  StageCounts& counts = result.counts;
  StageDurations& durations = result.durations;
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
  durations.pose_lookup_us = timer.lap();
  if (!pose.ok()) {
    result.error = ProcessError::kNoPose;
    result.pose_error = pose.error;
    result.message = pose.message;
    return result;
  }

  decodeXyzInto(cloud, parameters_.decode, impl_->decoded);
  durations.decode_us = timer.lap();
  if (!impl_->decoded.ok()) {
    result.error = ProcessError::kMalformedCloud;
    result.decode_error = impl_->decoded.error;
    result.message = impl_->decoded.message;
    return result;
  }
  counts.finite = impl_->decoded.points.size();

  std::vector<Point3f>& points = impl_->base_link;
  detail::transformAndCrop(impl_->decoded.points, impl_->mounting, parameters_.min_range,
                           parameters_.crop, parameters_.self_filter, points);
  counts.cropped = points.size();
  durations.crop_us = timer.lap();
  detail::thinScanLines(points, parameters_.predecimation_size);
  counts.predecimated = points.size();
  durations.predecimate_us = timer.lap();
  impl_->ground.removeGround(points);
  counts.above_ground = points.size();
  durations.ground_us = timer.lap();
  impl_->pcl.voxelize(points);
  counts.voxelized = points.size();
  durations.voxel_us = timer.lap();
  impl_->pcl.removeIsolated(points);
  counts.without_isolated = points.size();
  durations.outlier_us = timer.lap();
  detail::capPoints(points, parameters_.max_output_points);
  counts.output = points.size();
  detail::transformPoints(points, pose.pose.transform(), result.points);
  durations.to_odom_us = timer.lap();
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
