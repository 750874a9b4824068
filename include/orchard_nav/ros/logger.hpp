// Logging as rcutils/rcl do it: a console line in the ROS 2 format
// (`[INFO] [1700000000.123456789] [planner]: message`, on stderr), and each record handed to a
// LogSink (the node's /rosout publisher, rosout.hpp). Levels as `--log-level` sets them;
// throttled variants for per-message warnings.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>

namespace orchard_nav::ros {

/// rcutils' severities; the values are rcl_interfaces/msg/Log's levels.
enum class LogLevel : std::uint8_t {
  kDebug = 10,
  kInfo = 20,
  kWarn = 30,
  kError = 40,
  kFatal = 50
};

/// "debug", "info", "warn", "error", "fatal" (any case, as rcutils accepts them).
/// @throws std::invalid_argument for anything else.
LogLevel parseLogLevel(const std::string& text);

/// A log message with the place in the source that logged it: converting to LogText at a call
/// site (`logger.warn("…")`) records that call site's file, function and line.
struct LogText {
  template <typename Text, typename = std::enable_if_t<std::is_convertible_v<Text&&, std::string>>>
  LogText(Text&& message, const char* source_file = __builtin_FILE(),  // NOLINT: implicit
          const char* source_function = __builtin_FUNCTION(), int source_line = __builtin_LINE())
      : text(std::forward<Text>(message)),
        file(source_file),
        function(source_function),
        line(source_line) {}
  std::string text;
  const char* file;
  const char* function;
  int line;
};

/// One record, as /rosout carries it.
struct LogRecord {
  std::int64_t stamp_ns = 0;  ///< system time
  LogLevel level = LogLevel::kInfo;
  std::string name;  ///< the logger's name
  std::string message, file, function;
  std::uint32_t line = 0;
};

/// Where records go besides the console. write() is called on the logging thread, so it must
/// return at once (RosoutPublisher queues the record for its own thread).
class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void write(LogRecord record) = 0;
};

class Logger {
 public:
  /// Records below `threshold` are dropped; `console` writes the stderr line.
  explicit Logger(std::string name, LogLevel threshold = defaultThreshold(), bool console = true)
      : name_(std::move(name)), threshold_(threshold), console_(console) {}

  void log(LogLevel level, LogText message) const;
  void debug(LogText m) const { log(LogLevel::kDebug, std::move(m)); }
  void info(LogText m) const { log(LogLevel::kInfo, std::move(m)); }
  void warn(LogText m) const { log(LogLevel::kWarn, std::move(m)); }
  void error(LogText m) const { log(LogLevel::kError, std::move(m)); }
  void fatal(LogText m) const { log(LogLevel::kFatal, std::move(m)); }

  /// Logs at most once per `period` for each `key` (e.g. one key per kind of bad input);
  /// returns whether the message passed the throttle (a debug line may still be filtered).
  bool logThrottled(LogLevel level, const std::string& key, std::chrono::milliseconds period,
                    LogText message);

  const std::string& name() const { return name_; }
  LogLevel threshold() const { return threshold_; }
  void setThreshold(LogLevel level) { threshold_ = level; }
  void setConsole(bool on) { console_ = on; }
  /// Every record at or above the threshold also goes to `sink` (null: none). Thread-safe.
  void setSink(std::shared_ptr<LogSink> sink);

  /// Formats one line exactly as written (without the newline); `stamp_ns` is wall time.
  static std::string format(LogLevel level, std::int64_t stamp_ns, const std::string& name,
                            const std::string& message);
  /// INFO, or DEBUG when ORCHARD_NAV_LOG_DEBUG=1 (before `--log-level` existed).
  static LogLevel defaultThreshold();

 private:
  std::string name_;
  LogLevel threshold_;
  bool console_;
  mutable std::mutex sink_mutex_;
  std::shared_ptr<LogSink> sink_;
  std::mutex mutex_;
  std::map<std::string, std::chrono::steady_clock::time_point> last_;
};

}  // namespace orchard_nav::ros
