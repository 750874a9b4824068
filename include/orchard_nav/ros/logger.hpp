// Console logging in the ROS 2 format: `[INFO] [1700000000.123456789] [planner]: message`,
// on stderr as rcutils does by default; throttled variants for per-message warnings.
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace orchard_nav::ros {

enum class LogLevel { kDebug, kInfo, kWarn, kError, kFatal };

class Logger {
 public:
  explicit Logger(std::string name) : name_(std::move(name)) {}

  void log(LogLevel level, const std::string& message) const;
  void debug(const std::string& m) const { log(LogLevel::kDebug, m); }
  void info(const std::string& m) const { log(LogLevel::kInfo, m); }
  void warn(const std::string& m) const { log(LogLevel::kWarn, m); }
  void error(const std::string& m) const { log(LogLevel::kError, m); }

  /// Logs at most once per `period` for each `key` (e.g. one key per kind of bad input);
  /// returns whether the message passed the throttle (a debug line may still be filtered).
  bool logThrottled(LogLevel level, const std::string& key, std::chrono::milliseconds period,
                    const std::string& message);

  const std::string& name() const { return name_; }

  /// Formats one line exactly as written (without the newline); `stamp_ns` is wall time.
  static std::string format(LogLevel level, std::int64_t stamp_ns, const std::string& name,
                            const std::string& message);

 private:
  std::string name_;
  std::mutex mutex_;
  std::map<std::string, std::chrono::steady_clock::time_point> last_;
};

}  // namespace orchard_nav::ros
