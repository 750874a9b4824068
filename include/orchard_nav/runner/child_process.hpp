// A child process (a node the runner starts, or a test's peer): started with extra environment
// variables and optionally its stdout/stderr in a log file; ended with SIGTERM, then SIGKILL,
// so nothing is left running. Header-only so tests use it without linking the runner.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace orchard_nav::runner {

class ChildProcess {
 public:
  /// Starts argv[0] (a path) with this process's environment and `extra_env` ("NAME=value"),
  /// an entry replacing an inherited variable of the same name (getenv() returns the first of
  /// two equal names, so an appended ROS_DOMAIN_ID would lose to the shell's); with a
  /// `log_path`, the child's stdout and stderr go there. @throws std::runtime_error.
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env,
               const std::string& log_path = "");
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  void signal(int sig);
  /// Waits up to `timeout`; returns the exit status (128 + signal if killed), or -1 if still
  /// running.
  int wait(std::chrono::milliseconds timeout);
  /// SIGTERM, then SIGKILL after `grace`; returns the exit status.
  int stop(std::chrono::milliseconds grace = std::chrono::seconds(3));

 private:
  pid_t pid_ = -1;
  int status_ = -1;
};

// Definitions.

inline ChildProcess::ChildProcess(const std::vector<std::string>& argv,
                                  const std::vector<std::string>& extra_env,
                                  const std::string& log_path) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: empty argv");
  const auto nameOf = [](const std::string& entry) { return entry.substr(0, entry.find('=')); };
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string inherited(*e);
    bool replaced = false;
    for (const auto& extra : extra_env) replaced = replaced || nameOf(extra) == nameOf(inherited);
    if (!replaced) env.push_back(inherited);
  }
  env.insert(env.end(), extra_env.begin(), extra_env.end());
  std::vector<char*> c_argv, c_env;
  for (const auto& a : argv) c_argv.push_back(const_cast<char*>(a.c_str()));
  for (const auto& e : env) c_env.push_back(const_cast<char*>(e.c_str()));
  c_argv.push_back(nullptr);
  c_env.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!log_path.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  // The child must not inherit our blocked SIGINT/SIGTERM (SignalWatcher blocks them).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  const int rc = posix_spawn(&pid_, c_argv[0], &actions, &attr, c_argv.data(), c_env.data());
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0]);
  }
}

inline ChildProcess::~ChildProcess() { stop(); }

inline void ChildProcess::signal(int sig) {
  if (pid_ > 0) ::kill(pid_, sig);
}

inline bool ChildProcess::running() { return wait(std::chrono::milliseconds(0)) < 0 && pid_ > 0; }

inline int ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (pid_ > 0) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return status_;
}

inline int ChildProcess::stop(std::chrono::milliseconds grace) {
  if (pid_ <= 0) return status_;
  signal(SIGTERM);
  if (wait(grace) < 0) {
    signal(SIGKILL);
    wait(std::chrono::seconds(3));
  }
  return status_;
}

}  // namespace orchard_nav::runner
