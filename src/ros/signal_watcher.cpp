#include "orchard_nav/ros/signal_watcher.hpp"

#include <pthread.h>
#include <signal.h>

namespace orchard_nav::ros {
namespace {

// SIGUSR2 only ends the watcher thread when the watcher is destroyed without a signal.
sigset_t watchedSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR2);
  return set;
}

}  // namespace

SignalWatcher::SignalWatcher(std::function<void(int)> on_signal)
    : on_signal_(std::move(on_signal)) {
  const sigset_t set = watchedSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  thread_ = std::thread([this] {
    const sigset_t watched = watchedSignals();
    while (true) {
      int signal = 0;
      if (sigwait(&watched, &signal) != 0) continue;
      if (signal == SIGUSR2) return;
      onSignal(signal);
    }
  });
}

void SignalWatcher::onSignal(int signal) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    received_ = signal;
    if (bound_ != nullptr) bound_->shutdown();
  }
  if (on_signal_) on_signal_(signal);
}

ShutdownBinding::ShutdownBinding(SignalWatcher& watcher, Executor& executor) : watcher_(watcher) {
  std::lock_guard<std::mutex> lock(watcher_.mutex_);
  watcher_.bound_ = &executor;
  if (watcher_.received_.load() != 0) executor.shutdown();
}

ShutdownBinding::~ShutdownBinding() {
  std::lock_guard<std::mutex> lock(watcher_.mutex_);
  watcher_.bound_ = nullptr;
}

SignalWatcher::~SignalWatcher() {
  pthread_kill(thread_.native_handle(), SIGUSR2);
  thread_.join();
}

}  // namespace orchard_nav::ros
