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
      received_ = signal;
      on_signal_(signal);
    }
  });
}

SignalWatcher::~SignalWatcher() {
  pthread_kill(thread_.native_handle(), SIGUSR2);
  thread_.join();
}

}  // namespace orchard_nav::ros
