// Warnings of a node, rate-limited per cause (at most once per kWarnPeriod for each key), and its
// refused wire input: counted per topic and warned about naming the resolved topic and the reason.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::components {

class ThrottledWarnings {
 public:
  static constexpr std::chrono::milliseconds kWarnPeriod{1000};

  /// @param node must outlive this object (its logger and name resolution are used).
  explicit ThrottledWarnings(ros::Node& node) : node_(node) {}

  /// A warning at most once per kWarnPeriod for each `key`.
  void warn(const std::string& key, const std::string& message) {
    node_.logger().logThrottled(ros::LogLevel::kWarn, key, kWarnPeriod, message);
  }

  /// Counts a refused message of `topic`: "ignoring /topic: reason (n rejected so far)".
  void reject(const std::string& topic, const std::string& reason) {
    const auto count = ++counts_[topic];
    warn("reject " + topic, "ignoring " + node_.resolve(topic) + ": " + reason + " (" +
                                std::to_string(count) + " rejected so far)");
  }

  /// Counts (under `speeds_topic`) a waypoint list and a speed list of different lengths:
  /// "/waypoints has 3 poses but /waypoint_speeds has 2 speeds: waiting for a matching pair".
  void rejectWaypointPair(const std::string& poses_topic, std::size_t n_poses,
                          const std::string& speeds_topic, std::size_t n_speeds) {
    const auto count = ++counts_[speeds_topic];
    warn("pair " + poses_topic, node_.resolve(poses_topic) + " has " + std::to_string(n_poses) +
                                    " poses but " + node_.resolve(speeds_topic) + " has " +
                                    std::to_string(n_speeds) +
                                    " speeds: waiting for a matching pair (" +
                                    std::to_string(count) + " mismatches so far)");
  }

  /// Messages of `topic` refused so far.
  std::uint64_t count(const std::string& topic) const {
    const auto it = counts_.find(topic);
    return it == counts_.end() ? 0 : it->second;
  }

 private:
  ros::Node& node_;
  std::map<std::string, std::uint64_t> counts_;
};

}  // namespace orchard_nav::components
