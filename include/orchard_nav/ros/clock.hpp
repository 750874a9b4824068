// The ROS clock of a node: system time, or the latest /clock sample when use_sim_time is on.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

namespace orchard_nav::ros {

class Clock {
 public:
  explicit Clock(bool use_sim_time = false) : sim_(use_sim_time) {}

  bool isSimTime() const { return sim_; }
  /// Nanoseconds since the epoch; with sim time, 0 until the first /clock arrives.
  std::int64_t nowNs() const {
    if (sim_) return sim_now_ns_.load();
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
  }
  double nowSeconds() const { return static_cast<double>(nowNs()) * 1e-9; }
  /// Whether the clock has a time yet (always, unless waiting for the first /clock).
  bool started() const { return !sim_ || sim_now_ns_.load() > 0; }
  /// Sim time only moves forward; an older /clock sample is ignored.
  void setSimTime(std::int64_t ns) {
    std::int64_t current = sim_now_ns_.load();
    while (ns > current && !sim_now_ns_.compare_exchange_weak(current, ns)) {
    }
  }

 private:
  bool sim_;
  std::atomic<std::int64_t> sim_now_ns_{0};
};

}  // namespace orchard_nav::ros
