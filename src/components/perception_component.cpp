#include "orchard_nav/components/perception_component.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "message_conversions.hpp"
#include "orchard_nav/ros/time.hpp"
#include "perception_conversions.hpp"
#include "text_format.hpp"

namespace orchard_nav::components {
namespace {

namespace conv = perception_conversions;
using perception::ProcessError;
using std::chrono::milliseconds;
using text_format::fixed;

constexpr milliseconds kWarnPeriod{1000};
constexpr const char* kBaseFrame = "base_link";

/// Median of `values` (reordered); 0 when empty.
double median(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

std::uint64_t PerceptionCounts::rejectedTotal() const {
  std::uint64_t total = 0;
  for (const auto& [reason, count] : clouds_rejected) total += count;
  return total;
}

struct PerceptionComponent::Endpoints {
  std::shared_ptr<ros::Publisher<sensor_msgs::msg::PointCloud2>> obstacles;
  std::shared_ptr<ros::Subscription<sensor_msgs::msg::PointCloud2>> cloud;
  std::shared_ptr<ros::Subscription<nav_msgs::msg::Odometry>> odom;
  std::shared_ptr<ros::Subscription<tf2_msgs::msg::TFMessage>> tf_static;
  std::unique_ptr<ros::Timer> status_timer;
};

PerceptionComponent::PerceptionComponent(ros::Context& context, ros::NodeOptions options)
    : node_(context, std::move(options)) {
  declareParameters();
  node_.finishParameters();
  pipeline_.emplace(params_);
  poses_.emplace(pose_buffer_params_);
  enableLiveTuning();
  createEndpoints();
  const auto& m = params_.mounting;
  node_.logger().info(
      "obstacle points from " + node_.resolve("ouster/points") + " (frame " +
      (params_.sensor_frame.empty() ? std::string("any") : "'" + params_.sensor_frame + "'") +
      ", mounted at (" + fixed(m.x) + ", " + fixed(m.y) + ", " + fixed(m.z) + ") m rpy (" +
      fixed(m.roll, 3) + ", " + fixed(m.pitch, 3) + ", " + fixed(m.yaw, 3) +
      ") rad in base_link) with poses from " + node_.resolve("odom") + ", publishing " +
      node_.resolve("obstacle_points") + " in " + msg_conv::kOdomFrame);
}

PerceptionComponent::~PerceptionComponent() = default;

void PerceptionComponent::onShutdown() {
  node_.logger().info("shutdown after " + std::to_string(counts_.clouds_received) +
                      " clouds received, " + std::to_string(counts_.clouds_published) +
                      " published");
}

void PerceptionComponent::createEndpoints() {
  endpoints_ = std::make_unique<Endpoints>();
  auto& e = *endpoints_;
  e.obstacles = node_.createPublisher<sensor_msgs::msg::PointCloud2>("obstacle_points",
                                                                     ros::Qos::defaults(1));
  e.odom = node_.createSubscription<nav_msgs::msg::Odometry>(
      "odom", ros::Qos::sensorData(),
      [this](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) { onOdometry(*m); });
  // After a slow cycle only the newest of the waiting scans is worth processing (executor.hpp).
  e.cloud = node_.createSubscription<sensor_msgs::msg::PointCloud2>(
      "ouster/points", ros::Qos::sensorData(),
      [this](const std::shared_ptr<const sensor_msgs::msg::PointCloud2>& m) { onCloud(*m); },
      ros::Delivery::kNewestOnly);
  if (settings_.mounting_from_tf_static) {
    mounting_known_ = false;
    // tf2_ros StaticListenerQoS: reliable, transient local, depth 100.
    e.tf_static = node_.createSubscription<tf2_msgs::msg::TFMessage>(
        "/tf_static",
        ros::Qos{ros::Qos::Reliability::kReliable, ros::Qos::Durability::kTransientLocal, 100},
        [this](const std::shared_ptr<const tf2_msgs::msg::TFMessage>& m) {
          onStaticTransforms(*m);
        });
  }
  const auto period = ros::durationFromSeconds(settings_.status_period);
  e.status_timer = node_.createTimer(period, [this] { logStatus(); });
}

void PerceptionComponent::onOdometry(const nav_msgs::msg::Odometry& msg) {
  try {
    poses_->insert(conv::stampedPoseFromOdometry(msg));
    ++counts_.odometry_received;
  } catch (const std::invalid_argument& e) {
    const auto count = ++counts_.odometry_rejected;
    node_.logger().logThrottled(ros::LogLevel::kWarn, "bad odom", kWarnPeriod,
                                "ignoring " + node_.resolve("odom") + ": " + e.what() + " (" +
                                    std::to_string(count) + " rejected so far)");
  }
}

void PerceptionComponent::onStaticTransforms(const tf2_msgs::msg::TFMessage& msg) {
  std::optional<perception::MountingPose> mounting;
  try {
    mounting = conv::mountingFromStaticTransforms(msg, kBaseFrame, params_.sensor_frame);
  } catch (const std::invalid_argument& e) {
    node_.logger().logThrottled(ros::LogLevel::kWarn, "bad tf_static", kWarnPeriod,
                                std::string("ignoring /tf_static: ") + e.what());
    return;
  }
  if (!mounting) return;  // another frame's transform
  perception::Parameters candidate = params_;
  candidate.mounting = *mounting;
  try {
    candidate.validate();
  } catch (const std::invalid_argument& e) {
    node_.logger().logThrottled(ros::LogLevel::kWarn, "bad tf_static", kWarnPeriod,
                                std::string("ignoring the /tf_static mounting: ") + e.what());
    return;
  }
  params_ = candidate;
  pipeline_.emplace(params_);
  mounting_known_ = true;
  const auto& m = params_.mounting;
  node_.logger().info("mounting of '" + params_.sensor_frame + "' from /tf_static: (" + fixed(m.x) +
                      ", " + fixed(m.y) + ", " + fixed(m.z) + ") m rpy (" + fixed(m.roll, 3) +
                      ", " + fixed(m.pitch, 3) + ", " + fixed(m.yaw, 3) + ") rad in base_link");
}

void PerceptionComponent::rejectCloud(const std::string& reason, const std::string& message) {
  const auto count = ++counts_.clouds_rejected[reason];
  node_.logger().logThrottled(ros::LogLevel::kWarn, "reject " + reason, kWarnPeriod,
                              "rejected a cloud on " + node_.resolve("ouster/points") + ": " +
                                  reason + ": " + message + " (" + std::to_string(count) +
                                  " such so far)");
}

void PerceptionComponent::onCloud(const sensor_msgs::msg::PointCloud2& msg) {
  const auto received = std::chrono::steady_clock::now();
  ++counts_.clouds_received;
  if (!mounting_known_) {
    rejectCloud("no_mounting", "waiting for " + std::string(kBaseFrame) + " -> " +
                                   params_.sensor_frame + " on /tf_static");
    return;
  }
  try {
    msg_conv::toNanoseconds(msg.header().stamp());
  } catch (const std::invalid_argument& e) {
    rejectCloud("bad_stamp", e.what());
    return;
  }
  const perception::ProcessResult result =
      pipeline_->process(msg_conv::toPointCloudHeader(msg),
                         perception::PointBytes{msg.data().data(), msg.data().size()}, *poses_);
  switch (result.error) {
    case ProcessError::kNone:
      break;
    case ProcessError::kNoPose: {
      const auto count = ++counts_.clouds_without_pose;
      node_.logger().logThrottled(ros::LogLevel::kWarn, "no pose", kWarnPeriod,
                                  "dropped a cloud: " + result.message + " (" +
                                      std::to_string(count) + " dropped without a pose so far)");
      return;
    }
    case ProcessError::kMalformedCloud:
      rejectCloud(perception::toString(result.decode_error), result.message);
      return;
    case ProcessError::kWrongFrame:
      rejectCloud("wrong_frame", result.message);
      return;
  }
  if (result.counts.input > 0 && result.counts.finite == 0) {
    // A scan without one finite return (a blinded sensor, or NaN/Inf written by a faulty
    // driver) says nothing about obstacles: published as an empty obstacle cloud it would tell
    // the planner that the way is clear.
    rejectCloud("no_finite_points",
                "all " + std::to_string(result.counts.input) + " points are NaN or infinite");
    return;
  }
  endpoints_->obstacles->publish(conv::obstacleCloudMessage(result.points, result.stamp_ns));
  ++counts_.clouds_published;
  last_stages_ = result.counts;
  latencies_ms_.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - received)
          .count());
}

void PerceptionComponent::logStatus() {
  const PerceptionCounts& c = counts_;
  std::string line = "status: clouds received " + std::to_string(c.clouds_received) +
                     ", published " + std::to_string(c.clouds_published) +
                     ", dropped without pose " + std::to_string(c.clouds_without_pose) +
                     ", rejected " + std::to_string(c.rejectedTotal());
  if (!c.clouds_rejected.empty()) {
    std::string reasons;
    for (const auto& [reason, count] : c.clouds_rejected) {
      reasons += (reasons.empty() ? "" : ", ") + reason + " " + std::to_string(count);
    }
    line += " (" + reasons + ")";
  }
  line += "; odometry " + std::to_string(c.odometry_received) + " (rejected " +
          std::to_string(c.odometry_rejected) + ")";
  if (latencies_ms_.empty()) {
    line += "; no cloud published in the last " + fixed(settings_.status_period, 1) + " s";
  } else {
    const std::size_t window = latencies_ms_.size();
    const perception::StageCounts& s = last_stages_;
    line += "; p50 processing " + fixed(median(latencies_ms_)) + " ms over " +
            std::to_string(window) + " clouds; last points " + std::to_string(s.input) + " in, " +
            std::to_string(s.finite) + " finite, " + std::to_string(s.cropped) + " cropped, " +
            std::to_string(s.above_ground) + " above ground, " + std::to_string(s.output) + " out";
  }
  latencies_ms_.clear();
  node_.logger().info(line);
}

}  // namespace orchard_nav::components
