#include "orchard_nav/ros/logger.hpp"

#include <cstdio>
#include <cstdlib>

namespace orchard_nav::ros {
namespace {

const char* levelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return "DEBUG";
    case LogLevel::kInfo:
      return "INFO";
    case LogLevel::kWarn:
      return "WARN";
    case LogLevel::kError:
      return "ERROR";
    case LogLevel::kFatal:
      return "FATAL";
  }
  return "INFO";
}

bool debugEnabled() {
  static const bool enabled = [] {
    const char* v = std::getenv("ORCHARD_NAV_LOG_DEBUG");
    return v != nullptr && std::string(v) == "1";
  }();
  return enabled;
}

}  // namespace

std::string Logger::format(LogLevel level, std::int64_t stamp_ns, const std::string& name,
                           const std::string& message) {
  char stamp[32];
  std::snprintf(stamp, sizeof(stamp), "%lld.%09lld", static_cast<long long>(stamp_ns / 1000000000),
                static_cast<long long>(stamp_ns % 1000000000));
  return std::string("[") + levelName(level) + "] [" + stamp + "] [" + name + "]: " + message;
}

void Logger::log(LogLevel level, const std::string& message) const {
  if (level == LogLevel::kDebug && !debugEnabled()) return;
  const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                       .count();
  const std::string line = format(level, now, name_, message) + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);  // one write: lines of threads don't mix
}

bool Logger::logThrottled(LogLevel level, const std::string& key, std::chrono::milliseconds period,
                          const std::string& message) {
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = last_.find(key);
    if (it != last_.end() && now - it->second < period) return false;
    last_[key] = now;
  }
  log(level, message);
  return true;
}

}  // namespace orchard_nav::ros
