// PointCloud2 from the LiDAR -> obstacle points in odom (docs/design.md section 6).
//
// Stages, in this order (cheapest and most reducing first; PCL only on what remains):
//   1. frame check, pose lookup at the cloud stamp (fail fast: no decoding for a cloud that
//      would be dropped)
//   2. decode (validating; non-finite points skipped)               sensor frame
//   3. min range + mounting transform + crop box + self filter      base_link
//   4. pre-decimation: scan-line thinning to predecimation_size     base_link
//      (2-4 are one pass: each point is tested as it is read, so the cloud is read once and
//      no intermediate cloud is written)
//   5. ground removal (slope-limited lower envelope, ground_filter.hpp)
//   6. voxel grid (pcl::VoxelGrid, centroid per voxel_size voxel)
//   7. isolated-return removal (exact radius count over sorted cells, isolated_returns.hpp)
//   8. cap at max_output_points, transform by the pose at the stamp  odom
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "orchard_nav/geometry/point_cloud_data.hpp"
#include "orchard_nav/perception/cloud_decoder.hpp"
#include "orchard_nav/perception/parameters.hpp"
#include "orchard_nav/perception/point3f.hpp"
#include "orchard_nav/perception/pose_buffer.hpp"

namespace orchard_nav::perception {

/// Points remaining after each stage, for logging (all zero past a failed stage).
struct StageCounts {
  std::size_t input = 0;             ///< width * height (including NaN holes)
  std::size_t finite = 0;            ///< decoded finite points
  std::size_t cropped = 0;           ///< past min_range, in the crop box, not in the self filter
  std::size_t predecimated = 0;      ///< after scan-line thinning
  std::size_t above_ground = 0;      ///< after ground removal
  std::size_t voxelized = 0;         ///< after the voxel grid
  std::size_t without_isolated = 0;  ///< after the radius outlier removal
  std::size_t output = 0;            ///< published (after the max_output_points cap)
};

/// Time spent in each stage of one process() call, microseconds (for logging and the
/// benchmark; the stages are those of the file comment).
struct StageDurations {
  double pose_lookup_us = 0.0;
  double read_us = 0.0;  ///< stages 2-4 (decode, crop, thinning: one pass)
  double ground_us = 0.0;
  double voxel_us = 0.0;
  double outlier_us = 0.0;
  double to_odom_us = 0.0;
};

/// Why a cloud produced no output. The node counts these and warns, rate-limited.
enum class ProcessError {
  kNone = 0,
  kNoPose,          ///< no odometry pose within pose_tolerance_s of the stamp (see pose_error)
  kMalformedCloud,  ///< the decoder rejected the cloud (see decode_error)
  kWrongFrame,      ///< frame_id differs from the configured, non-empty sensor_frame
};

/// Short stable name ("none", "no_pose", "malformed_cloud", "wrong_frame").
const char* toString(ProcessError error);

struct ProcessResult {
  ProcessError error = ProcessError::kNone;
  DecodeError decode_error = DecodeError::kNone;
  PoseLookupError pose_error = PoseLookupError::kNone;
  std::string message;          ///< reason when !ok()
  std::int64_t stamp_ns = 0;    ///< the cloud's stamp
  std::vector<Point3f> points;  ///< obstacle points in odom
  StageCounts counts;
  StageDurations durations;      ///< wall time
  StageDurations cpu_durations;  ///< this thread's CPU time (what a loaded machine leaves out)

  bool ok() const { return error == ProcessError::kNone; }
};

/// The stages above with their buffers (reused between clouds, so a warm pipeline does not
/// allocate apart from the output). Not thread-safe: one instance per callback thread.
class ObstaclePipeline {
 public:
  /// @throws std::invalid_argument if parameters.validate() does.
  explicit ObstaclePipeline(const Parameters& parameters);
  ~ObstaclePipeline();
  ObstaclePipeline(const ObstaclePipeline&) = delete;
  ObstaclePipeline& operator=(const ObstaclePipeline&) = delete;

  /// Runs every stage on `cloud` (frame: the sensor, as mounted by parameters.mounting),
  /// placing the result in odom with poses.lookup(cloud stamp, pose_tolerance_s).
  /// Never throws for bad data: a malformed cloud or a missing pose gives !ok().
  ProcessResult process(const PointCloudData& cloud, const PoseBuffer& poses);

  /// As above with the point bytes borrowed from `bytes` (cloud.data is not read): a node
  /// passes its message's buffer and copies only the header and fields into `cloud`.
  ProcessResult process(const PointCloudData& cloud, PointBytes bytes, const PoseBuffer& poses);

  const Parameters& parameters() const { return parameters_; }

 private:
  struct Impl;
  Parameters parameters_;
  std::unique_ptr<Impl> impl_;
};

/// Packs points as an unorganised PointCloud2 (height 1) with fields x, y, z FLOAT32 at
/// offsets 0, 4, 8, point_step 12, little-endian, is_dense true.
PointCloudData packXyzCloud(const std::vector<Point3f>& points, std::int64_t stamp_ns,
                            const std::string& frame_id = "odom");

}  // namespace orchard_nav::perception
