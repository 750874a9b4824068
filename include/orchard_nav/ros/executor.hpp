// A single-threaded executor: every subscription, timer and service callback of the nodes of
// a process runs on the thread that calls spin(), one at a time, as with rclcpp's
// SingleThreadedExecutor. DDS listener threads only hand work over. The executor sleeps on a
// Fast DDS WaitSet with one GuardCondition (new work, a clock change or shutdown) and the
// time to the next timer, never in a polling loop.
#pragma once

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>

#include "orchard_nav/ros/clock.hpp"

namespace orchard_nav::ros {

class Executor {
 public:
  using TimerId = std::uint64_t;

  Executor();
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  /// Queues `work` to run on the spinning thread. Thread-safe.
  void post(std::function<void()> work);
  /// Calls `callback` every `period` of `clock`'s time (the first call one period from now).
  /// On a sim clock the timer follows /clock. @pre period > 0.
  TimerId addTimer(std::chrono::nanoseconds period, const Clock& clock,
                   std::function<void()> callback);
  void removeTimer(TimerId id);
  /// Wakes the executor so that sim-time timers are re-evaluated (after a /clock sample).
  void wake();

  /// Runs callbacks until shutdown().
  void spin();
  /// Runs callbacks until `done()` is true, shutdown() or `timeout`; returns `done()`.
  bool spinUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout);
  /// Stops spin() from any thread (e.g. the signal watcher). Idempotent.
  void shutdown();
  bool ok() const;

 private:
  struct Timer {
    std::chrono::nanoseconds period;
    const Clock* clock;
    std::int64_t next_due_ns;
    std::function<void()> callback;
  };
  /// Runs queued work and due timers; returns the wall time to wait for the next timer.
  std::chrono::nanoseconds runReady();

  mutable std::mutex mutex_;
  std::deque<std::function<void()>> queue_;
  std::map<TimerId, Timer> timers_;
  TimerId next_timer_id_ = 1;
  bool shutdown_ = false;
  eprosima::fastdds::dds::GuardCondition wake_;
  eprosima::fastdds::dds::WaitSet wait_set_;
};

}  // namespace orchard_nav::ros
