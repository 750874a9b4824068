// A child process for multi-process tests: started with extra environment variables, ended
// with SIGTERM (then SIGKILL) when the test is done, so nothing is left running.
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace orchard_nav::test {

class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env) {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) env.emplace_back(*e);
    env.insert(env.end(), extra_env.begin(), extra_env.end());
    std::vector<char*> c_argv, c_env;
    for (const auto& a : argv) c_argv.push_back(const_cast<char*>(a.c_str()));
    for (const auto& e : env) c_env.push_back(const_cast<char*>(e.c_str()));
    c_argv.push_back(nullptr);
    c_env.push_back(nullptr);
    if (posix_spawn(&pid_, c_argv[0], nullptr, nullptr, c_argv.data(), c_env.data()) != 0) {
      throw std::runtime_error("cannot start " + argv[0]);
    }
  }
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) {
    if (pid_ > 0) ::kill(pid_, sig);
  }
  /// Waits up to `timeout` for the child to exit; returns its exit status or -1 if running.
  int wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return status_;
  }
  /// SIGTERM, then SIGKILL after 3 s; returns the exit status.
  int stop() {
    if (pid_ <= 0) return status_;
    signal(SIGTERM);
    if (wait(std::chrono::seconds(3)) < 0) {
      signal(SIGKILL);
      wait(std::chrono::seconds(3));
    }
    return status_;
  }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
};

/// A domain id for one test run, so concurrent test runs on a machine do not see each other.
inline int testDomainId(int offset) {
  return static_cast<int>((static_cast<unsigned>(getpid()) + static_cast<unsigned>(offset)) % 200u) + 10;
}

}  // namespace orchard_nav::test
