// The stdout log of a test's child process, read while it runs: a test waits (with a generous
// time-out, never a fixed sleep) until a line appears, and reads the lines it printed.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace orchard_nav::test {

class ProcessLog {
 public:
  /// A log file in the test's temporary directory, named after `tag` and this process.
  explicit ProcessLog(const std::string& tag)
      : path_("/tmp/orchard_nav_" + tag + "_" + std::to_string(::getpid()) + ".log") {
    std::remove(path_.c_str());
  }
  ~ProcessLog() { std::remove(path_.c_str()); }
  ProcessLog(const ProcessLog&) = delete;
  ProcessLog& operator=(const ProcessLog&) = delete;

  const std::string& path() const { return path_; }

  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::ifstream in(path_);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
  std::string text() const {
    std::string all;
    for (const std::string& line : lines()) all += line + "\n";
    return all;
  }
  /// Whether a line satisfies `match`.
  bool has(const std::function<bool(const std::string&)>& match) const {
    for (const std::string& line : lines()) {
      if (match(line)) return true;
    }
    return false;
  }
  bool hasLine(const std::string& exact) const {
    return has([&](const std::string& l) { return l == exact; });
  }
  /// The last line starting with `prefix`, or "" when none.
  std::string last(const std::string& prefix) const {
    std::string found;
    for (const std::string& line : lines()) {
      if (line.compare(0, prefix.size(), prefix) == 0) found = line;
    }
    return found;
  }

  /// Polls `done` every 50 ms until it holds or `timeout` passes; returns whether it held.
  static bool waitFor(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!done()) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return true;
  }

 private:
  std::string path_;
};

}  // namespace orchard_nav::test
