// A single-threaded executor: every subscription, timer and service callback of the nodes of
// a process runs on the thread that calls spin(), one at a time, as with rclcpp's
// SingleThreadedExecutor. The executor sleeps on a Fast DDS WaitSet with one GuardCondition
// (new data, new work, a clock change or shutdown) and the time to the next timer, never in a
// polling loop.
//
// Subscription samples are taken on the spinning thread, as rclcpp takes them: a DDS listener
// thread only marks its reader ready (notifyData), and the sample stays in the DataReader's
// KEEP_LAST history until the spinning thread takes it. While a callback stalls, a reader
// therefore holds at most `depth` samples (older ones are overwritten by DDS), and when the
// executor resumes it takes what is newest. Each round of the executor runs, in this order:
//  1. work posted before the round (services, FIFO);
//  2. one sample from each reader that was ready when the round began, in the order they became
//     ready (a reader that still has data goes to the back, so one busy topic cannot starve
//     the others);
//  3. the timers that are due (missed periods are skipped, not burst).
// A round never waits while a reader is ready or a timer is due.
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
  using ReaderId = std::uint64_t;
  /// Takes from a reader at most what one callback handles and returns that callback bound to
  /// its sample, or an empty function when the reader had nothing. Runs on the spinning thread.
  using Take = std::function<std::function<void()>()>;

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
  /// Registers a reader whose samples `take` takes on the spinning thread. Thread-safe.
  ReaderId addReader(Take take);
  /// Marks the reader as holding data (from a DDS listener thread) and wakes the executor.
  /// Thread-safe; an unknown (removed) id is ignored.
  void notifyData(ReaderId id);
  /// Unregisters the reader. When it returns, its `take` is not running and is never called
  /// again, so the caller may delete the DataReader. Thread-safe, also from a callback.
  void removeReader(ReaderId id);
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
  struct Reader {
    Take take;
    bool queued = false;  ///< in ready_
  };
  /// Runs one round (see the file comment); returns the wall time to wait for the next timer.
  std::chrono::nanoseconds runReady();
  /// Takes and runs one sample of each reader ready at the start of the round.
  void takeReady();

  mutable std::mutex mutex_;
  std::deque<std::function<void()>> queue_;
  std::map<TimerId, Timer> timers_;
  TimerId next_timer_id_ = 1;
  std::map<ReaderId, Reader> readers_;
  std::deque<ReaderId> ready_;
  ReaderId next_reader_id_ = 1;
  /// Held while a Take runs (on the spinning thread) and by removeReader, so that a reader is
  /// never removed in the middle of a take; never held while a callback runs.
  std::mutex take_mutex_;
  bool shutdown_ = false;
  eprosima::fastdds::dds::GuardCondition wake_;
  eprosima::fastdds::dds::WaitSet wait_set_;
};

}  // namespace orchard_nav::ros
