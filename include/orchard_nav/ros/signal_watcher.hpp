// Clean shutdown on SIGINT/SIGTERM without work in a signal handler: the signals are blocked
// in every thread and one thread takes them with sigwait(), then calls `on_signal` (usually
// Executor::shutdown, which triggers the executor's guard condition).
//
// Construct it first in main(), before any thread exists (Fast DDS starts threads when the
// participant is created), so that every thread inherits the blocked mask.
//
// Race-free shutdown by construction: the watcher thread never holds a pointer to an executor
// that may be gone. An executor is reached only through a ShutdownBinding, declared right after
// the Context it belongs to, so it is destroyed before that Context on every path (return,
// exception); its destructor takes the watcher's mutex, which the watcher thread holds while it
// calls Executor::shutdown(), so when the binding is gone no call is in progress or can start.
// A signal that came before the binding existed shuts the executor down when it is bound.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

#include "orchard_nav/ros/executor.hpp"

namespace orchard_nav::ros {

class SignalWatcher {
 public:
  /// `on_signal` (optional) runs on the watcher thread after any bound executor is shut down.
  explicit SignalWatcher(std::function<void(int)> on_signal = {});
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

  /// The signal that arrived (SIGINT or SIGTERM), or 0.
  int received() const { return received_.load(); }

 private:
  friend class ShutdownBinding;
  void onSignal(int signal);

  std::function<void(int)> on_signal_;
  std::atomic<int> received_{0};
  std::mutex mutex_;
  Executor* bound_ = nullptr;  // guarded by mutex_; set only by a ShutdownBinding
  std::thread thread_;
};

/// While it lives, SIGINT/SIGTERM (or one that already came) shuts `executor` down. Declare it
/// right after the Context that owns `executor`. @pre one binding per watcher at a time.
class ShutdownBinding {
 public:
  ShutdownBinding(SignalWatcher& watcher, Executor& executor);
  ~ShutdownBinding();
  ShutdownBinding(const ShutdownBinding&) = delete;
  ShutdownBinding& operator=(const ShutdownBinding&) = delete;

 private:
  SignalWatcher& watcher_;
};

}  // namespace orchard_nav::ros
