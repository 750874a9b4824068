#include "orchard_nav/ros/logger.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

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

}  // namespace

LogLevel parseLogLevel(const std::string& text) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (LogLevel level :
       {LogLevel::kDebug, LogLevel::kInfo, LogLevel::kWarn, LogLevel::kError, LogLevel::kFatal}) {
    std::string name = levelName(level);
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == name) return level;
  }
  throw std::invalid_argument("log level '" + text +
                              "': expected debug, info, warn, error or fatal");
}

LogLevel Logger::defaultThreshold() {
  const char* v = std::getenv("ORCHARD_NAV_LOG_DEBUG");
  return v != nullptr && std::string(v) == "1" ? LogLevel::kDebug : LogLevel::kInfo;
}

std::string Logger::format(LogLevel level, std::int64_t stamp_ns, const std::string& name,
                           const std::string& message) {
  char stamp[32];
  std::snprintf(stamp, sizeof(stamp), "%lld.%09lld", static_cast<long long>(stamp_ns / 1000000000),
                static_cast<long long>(stamp_ns % 1000000000));
  return std::string("[") + levelName(level) + "] [" + stamp + "] [" + name + "]: " + message;
}

void Logger::setSink(std::shared_ptr<LogSink> sink) {
  std::lock_guard<std::mutex> lock(sink_mutex_);
  sink_ = std::move(sink);
}

void Logger::log(LogLevel level, LogText message) const {
  if (level < threshold_) return;
  const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                       .count();
  if (console_) {
    const std::string line = format(level, now, name_, message.text) + "\n";
    std::fwrite(line.data(), 1, line.size(), stderr);  // one write: lines of threads don't mix
  }
  std::shared_ptr<LogSink> sink;
  {
    std::lock_guard<std::mutex> lock(sink_mutex_);
    sink = sink_;
  }
  if (sink) {
    sink->write(LogRecord{now, level, name_, std::move(message.text), message.file,
                          message.function, static_cast<std::uint32_t>(std::max(0, message.line))});
  }
}

bool Logger::logThrottled(LogLevel level, const std::string& key, std::chrono::milliseconds period,
                          LogText message) {
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = last_.find(key);
    if (it != last_.end() && now - it->second < period) return false;
    last_[key] = now;
  }
  log(level, std::move(message));
  return true;
}

}  // namespace orchard_nav::ros
