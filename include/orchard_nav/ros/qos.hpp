// The QoS profiles of docs/design.md section 2, in rmw terms (reliability, durability, depth).
#pragma once

#include <cstdint>

namespace orchard_nav::ros {

struct Qos {
  enum class Reliability { kReliable, kBestEffort };
  enum class Durability { kVolatile, kTransientLocal };
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  std::int32_t depth = 10;  ///< KEEP_LAST depth

  /// rmw_qos_profile_default: reliable, volatile, keep last 10.
  static Qos defaults(std::int32_t depth = 10) {
    return {Reliability::kReliable, Durability::kVolatile, depth};
  }
  /// rmw_qos_profile_sensor_data: best effort, volatile, keep last 5.
  static Qos sensorData(std::int32_t depth = 5) {
    return {Reliability::kBestEffort, Durability::kVolatile, depth};
  }
  /// A latched topic: reliable, transient local, keep last 1 (/plan, /waypoints, …).
  static Qos latched(std::int32_t depth = 1) {
    return {Reliability::kReliable, Durability::kTransientLocal, depth};
  }
  /// rmw_qos_profile_services_default: reliable, volatile, keep last 10.
  static Qos services() { return {Reliability::kReliable, Durability::kVolatile, 10}; }
  /// A best-effort subscription to any publisher of the topic (a reliable writer matches a
  /// best-effort reader), keeping the newest sample only.
  static Qos bestEffortLatest() { return {Reliability::kBestEffort, Durability::kVolatile, 1}; }
};

}  // namespace orchard_nav::ros
