// ROS time on the wire (builtin_interfaces/msg/Time: int32 sec, uint32 nanosec < 10⁹) ⇄ seconds
// (double) ⇄ nanoseconds (int64, std::chrono), as rclcpp::Time converts them. The one place the
// components, the runner and the soak convert time. The checked conversions throw
// std::invalid_argument naming what is wrong, so a node can count the message, warn (throttled)
// and ignore it.
#pragma once

#include <chrono>
#include <cstdint>

#include "builtin_interfaces/msg/Time.h"

namespace orchard_nav::ros {

/// Nanoseconds in a second: a normalised builtin_interfaces/Time has nanosec below this.
inline constexpr std::uint32_t kNanosecondsPerSecond = 1'000'000'000u;

/// Whether nanosec < 10⁹ (the only times rclcpp produces and the checked conversions accept).
bool isNormalised(const builtin_interfaces::msg::Time& stamp);

/// sec + nanosec·10⁻⁹ [s]. @throws std::invalid_argument if nanosec ≥ 10⁹.
double toSeconds(const builtin_interfaces::msg::Time& stamp);

/// sec·10⁹ + nanosec [ns], exact in 64 bits. @throws std::invalid_argument if nanosec ≥ 10⁹.
std::int64_t toNanoseconds(const builtin_interfaces::msg::Time& stamp);

/// The time of `seconds`, rounded to the nearest nanosecond (sec = ⌊round(t·10⁹) / 10⁹⌋,
/// nanosec = the remainder, so nanosec < 10⁹ always).
/// @pre 0 ≤ seconds < 2³¹ − 1 (the largest int32 sec, kept clear of a rounding carry).
/// @throws std::invalid_argument for a negative or non-finite time, or one ≥ 2³¹ − 1 s.
builtin_interfaces::msg::Time toTimeMessage(double seconds);

/// The time of `ns` nanoseconds (a Clock::nowNs() value): sec = ⌊ns / 10⁹⌋, nanosec = the rest.
/// @pre 0 ≤ ns < (2³¹ − 1)·10⁹. @throws std::invalid_argument outside it.
builtin_interfaces::msg::Time timeFromNanoseconds(std::int64_t ns);

/// A duration of `seconds` as std::chrono::nanoseconds, rounded to the nearest nanosecond (a
/// timer period: `durationFromSeconds(1.0 / rate_hz)`).
/// @throws std::invalid_argument for a negative or non-finite value, or one above 9.2·10⁹ s.
std::chrono::nanoseconds durationFromSeconds(double seconds);

}  // namespace orchard_nav::ros
