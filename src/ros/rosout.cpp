#include "orchard_nav/ros/rosout.hpp"

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "orchard_nav/ros/endpoint.hpp"
#include "orchard_nav/ros/log_message.hpp"

namespace orchard_nav::ros {
namespace {

class RosoutPublisher : public LogSink {
 public:
  RosoutPublisher(Context& context, const std::string& ns, const std::string& name)
      : publisher_(context, ns, name, "rt/rosout", Qos::rosout()), thread_([this] { run(); }) {}

  ~RosoutPublisher() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }

  void write(LogRecord record) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (queue_.size() >= kRosoutQueueCapacity) {
        queue_.pop_front();
        ++dropped_;
      }
      queue_.push_back(std::move(record));
    }
    wake_.notify_one();
  }

 private:
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, everything published
      std::deque<LogRecord> batch;
      batch.swap(queue_);
      const std::size_t dropped = dropped_;
      dropped_ = 0;
      lock.unlock();
      if (dropped > 0) {
        std::fprintf(stderr, "[WARN] [rosout]: %zu log records dropped (queue of %zu full)\n",
                     dropped, kRosoutQueueCapacity);
      }
      for (LogRecord& record : batch) publish(record);
      lock.lock();
    }
  }

  void publish(LogRecord& record) {
    rcl_interfaces::msg::Log log;
    log.stamp().sec(static_cast<std::int32_t>(record.stamp_ns / 1000000000));
    log.stamp().nanosec(static_cast<std::uint32_t>(record.stamp_ns % 1000000000));
    log.level(static_cast<std::uint8_t>(record.level));
    log.name(std::move(record.name));
    log.msg(std::move(record.message));
    log.file(std::move(record.file));
    log.function(std::move(record.function));
    log.line(record.line);
    publisher_.publish(log);
  }

  Publisher<rcl_interfaces::msg::Log> publisher_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<LogRecord> queue_;
  std::size_t dropped_ = 0;
  bool stopping_ = false;
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace

std::shared_ptr<LogSink> makeRosoutPublisher(Context& context, const std::string& ns,
                                             const std::string& name) {
  return std::make_shared<RosoutPublisher>(context, ns, name);
}

}  // namespace orchard_nav::ros
