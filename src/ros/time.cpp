#include "orchard_nav/ros/time.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace orchard_nav::ros {

namespace {

void requireNormalised(const builtin_interfaces::msg::Time& stamp) {
  if (!isNormalised(stamp)) {
    throw std::invalid_argument("stamp nanosec " + std::to_string(stamp.nanosec()) +
                                " is not below 1e9");
  }
}

constexpr auto kMaxSeconds = static_cast<double>(std::numeric_limits<std::int32_t>::max());

}  // namespace

bool isNormalised(const builtin_interfaces::msg::Time& stamp) {
  return stamp.nanosec() < kNanosecondsPerSecond;
}

double toSeconds(const builtin_interfaces::msg::Time& stamp) {
  requireNormalised(stamp);
  return static_cast<double>(stamp.sec()) + 1e-9 * static_cast<double>(stamp.nanosec());
}

std::int64_t toNanoseconds(const builtin_interfaces::msg::Time& stamp) {
  requireNormalised(stamp);
  return static_cast<std::int64_t>(stamp.sec()) * kNanosecondsPerSecond +
         static_cast<std::int64_t>(stamp.nanosec());
}

builtin_interfaces::msg::Time toTimeMessage(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds >= kMaxSeconds) {
    throw std::invalid_argument("time " + std::to_string(seconds) +
                                " s is not finite and in [0, 2^31 - 1) s");
  }
  return timeFromNanoseconds(static_cast<std::int64_t>(std::llround(seconds * 1e9)));
}

builtin_interfaces::msg::Time timeFromNanoseconds(std::int64_t ns) {
  constexpr std::int64_t kMaxNs =
      static_cast<std::int64_t>(std::numeric_limits<std::int32_t>::max()) * kNanosecondsPerSecond;
  if (ns < 0 || ns >= kMaxNs) {
    throw std::invalid_argument("time " + std::to_string(ns) + " ns is not in [0, 2^31 - 1) s");
  }
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<std::int32_t>(ns / kNanosecondsPerSecond));
  t.nanosec(static_cast<std::uint32_t>(ns % kNanosecondsPerSecond));
  return t;
}

std::chrono::nanoseconds durationFromSeconds(double seconds) {
  // 9.2e9 s is just inside int64 nanoseconds (±9.22e18 ns).
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > 9.2e9) {
    throw std::invalid_argument("duration " + std::to_string(seconds) +
                                " s is not finite and in [0, 9.2e9] s");
  }
  return std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(seconds * 1e9)));
}

}  // namespace orchard_nav::ros
