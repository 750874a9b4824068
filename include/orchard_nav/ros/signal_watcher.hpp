// Clean shutdown on SIGINT/SIGTERM without work in a signal handler: the signals are blocked
// in every thread and one thread takes them with sigwait(), then calls `on_signal` (usually
// Executor::shutdown, which triggers the executor's guard condition).
//
// Construct it first in main(), before any thread exists (Fast DDS starts threads when the
// participant is created), so that every thread inherits the blocked mask.
#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace orchard_nav::ros {

class SignalWatcher {
 public:
  explicit SignalWatcher(std::function<void(int)> on_signal);
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

  /// The signal that arrived (SIGINT or SIGTERM), or 0.
  int received() const { return received_.load(); }

 private:
  std::function<void(int)> on_signal_;
  std::atomic<int> received_{0};
  std::thread thread_;
};

}  // namespace orchard_nav::ros
