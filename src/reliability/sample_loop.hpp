// The soak programs' main loop: spin the executor and call a sampler every period until the end
// or a stop request (both soak programs sample memory and counters this way).
#pragma once

#include <atomic>
#include <chrono>

#include "orchard_nav/ros/context.hpp"

namespace orchard_nav::reliability {

/// Spins `context`'s executor from `start` to `end` (steady clock), calling `sample()` at each
/// whole `period_s` after `start`, and returns early when `stop` is set.
template <class TimePoint, class EndTimePoint, class Sampler>
void spinAndSample(ros::Context& context, TimePoint start, EndTimePoint end, double period_s,
                   const std::atomic<bool>& stop, Sampler&& sample) {
  using Clock = std::chrono::steady_clock;
  Clock::time_point next_sample = start;
  while (!stop && Clock::now() < end) {
    next_sample +=
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
    context.executor().spinUntil([&] { return stop.load() || Clock::now() >= next_sample; },
                                 std::chrono::duration_cast<std::chrono::milliseconds>(
                                     next_sample - Clock::now() + std::chrono::milliseconds(1)));
    if (Clock::now() >= next_sample) sample();
  }
}

}  // namespace orchard_nav::reliability
