// The perception node (docs/design.md sections 2 and 6): a thin shell around
// perception::ObstaclePipeline. It buffers odometry poses, converts each LiDAR cloud, runs the
// pipeline and publishes the obstacle points in odom. It holds no algorithm.
//
// Topics (relative names, so `-r __ns:=/robot1` moves them; at the root they are these):
// clang-format off
//   /ouster/points    sensor_msgs/PointCloud2  sub, best effort keep last 5 (sensor data)
//   /odom             nav_msgs/Odometry        sub, best effort keep last 5 (any publisher);
//                                              frame odom, pose of base_link
//   /obstacle_points  sensor_msgs/PointCloud2  pub, reliable keep last 1; x, y, z float32 in
//                                              odom, stamped with the input cloud's stamp
// clang-format on
//
// Every cloud is answered by exactly one of: published (possibly empty: nothing in view),
// dropped for want of an odometry pose within pose_tolerance_s of its stamp, or rejected with
// its reason (a decoder reason such as row_step_mismatch, wrong_frame, bad_stamp). Drops and
// rejections are counted and warned about at most once a second per reason; a bad /odom
// message is counted, warned about and ignored. Every status_period (node clock) one line
// gives the counts and the median time from reception to publication.
// Callbacks run on the executor's single thread, so the pose buffer needs no lock.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/parameters/schema.hpp"
#include "orchard_nav/perception/obstacle_pipeline.hpp"
#include "orchard_nav/perception/parameters.hpp"
#include "orchard_nav/perception/pose_buffer.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::components {

/// The node's own settings (the pipeline's are perception::Parameters and the pose buffer's
/// perception::PoseBuffer::Parameters, declared 1:1).
struct PerceptionNodeSettings {
  double status_period = 5.0;  ///< [s] period of the status line on the node clock, (0, 3600]
  /// Take the mounting (base_link → sensor_frame) from /tf_static (robot_state_publisher, or
  /// the sim) instead of mounting.*; clouds are rejected (`no_mounting`) until it arrives.
  bool mounting_from_tf_static = false;
};

/// The node's own parameters, declared after the pipeline's and the pose buffer's schemas.
const parameters::Schema<PerceptionNodeSettings>& perceptionSettingsSchema();

/// What the node did with its inputs since it started (for tests and the status line).
struct PerceptionCounts {
  std::uint64_t clouds_received = 0;
  std::uint64_t clouds_published = 0;
  std::uint64_t clouds_without_pose = 0;  ///< dropped: no pose near the stamp
  /// Rejected clouds per reason: perception::toString(DecodeError) ("row_step_mismatch", ...),
  /// "wrong_frame", "bad_stamp" or "no_finite_points" (not one finite point in a non-empty scan).
  std::map<std::string, std::uint64_t> clouds_rejected;
  std::uint64_t odometry_received = 0;
  std::uint64_t odometry_rejected = 0;

  std::uint64_t rejectedTotal() const;
};

class PerceptionComponent {
 public:
  /// Declares every parameter, validates them (perception::Parameters::validate and
  /// PoseBuffer::Parameters::validate), then creates the endpoints and the status timer.
  /// @throws ros::ParameterError naming the parameter for a bad value or an unknown key.
  PerceptionComponent(ros::Context& context, ros::NodeOptions options);
  ~PerceptionComponent();

  /// Logs the final counts; nothing to stop (the planner stops on a stale cloud by itself).
  void onShutdown();

  ros::Node& node() { return node_; }
  const PerceptionCounts& counts() const { return counts_; }
  const perception::Parameters& pipelineParameters() const { return params_; }

 private:
  struct Endpoints;  // publisher, subscriptions, timer

  void declareParameters();
  /// Marks the crop box, voxel size and the like dynamic and applies accepted set_parameters
  /// requests (perception_live_tuning.cpp).
  void enableLiveTuning();
  std::string applyParameterChanges(const ros::ParameterChanges& changes);
  void createEndpoints();

  void onOdometry(const nav_msgs::msg::Odometry& msg);
  void onCloud(const sensor_msgs::msg::PointCloud2& msg);
  void onStaticTransforms(const tf2_msgs::msg::TFMessage& msg);
  /// Counts the cloud under `reason` and warns, at most once a second per reason.
  void rejectCloud(const std::string& reason, const std::string& message);
  void logStatus();

  ros::Node node_;
  perception::Parameters params_;
  perception::PoseBuffer::Parameters pose_buffer_params_;
  PerceptionNodeSettings settings_;
  std::optional<perception::ObstaclePipeline> pipeline_;
  std::optional<perception::PoseBuffer> poses_;
  std::unique_ptr<Endpoints> endpoints_;
  PerceptionCounts counts_;
  perception::StageCounts last_stages_;  ///< of the latest published cloud
  /// Reception-to-publication times of the clouds published since the last status line [ms].
  std::vector<double> latencies_ms_;
  bool mounting_known_ = true;  ///< false while waiting for /tf_static
};

}  // namespace orchard_nav::components
