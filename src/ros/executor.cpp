#include "orchard_nav/ros/executor.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace orchard_nav::ros {

using eprosima::fastdds::dds::ConditionSeq;
using eprosima::fastrtps::Duration_t;

Executor::Executor() { wait_set_.attach_condition(wake_); }

Executor::~Executor() { wait_set_.detach_condition(wake_); }

void Executor::post(std::function<void()> work) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(work));
  }
  wake_.set_trigger_value(true);
}

Executor::TimerId Executor::addTimer(std::chrono::nanoseconds period, const Clock& clock,
                                     std::function<void()> callback) {
  if (period.count() <= 0) throw std::invalid_argument("timer period must be positive");
  TimerId id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = next_timer_id_++;
    const std::int64_t now = clock.nowNs();
    timers_[id] =
        Timer{period, &clock, clock.started() ? now + period.count() : 0, std::move(callback)};
  }
  wake_.set_trigger_value(true);
  return id;
}

void Executor::removeTimer(TimerId id) {
  std::lock_guard<std::mutex> lock(mutex_);
  timers_.erase(id);
}

Executor::ReaderId Executor::addReader(Take take) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ReaderId id = next_reader_id_++;
  readers_[id] = Reader{std::move(take), false};
  return id;
}

void Executor::notifyData(ReaderId id) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = readers_.find(id);
    if (it == readers_.end() || it->second.queued) return;
    it->second.queued = true;
    ready_.push_back(id);
  }
  wake_.set_trigger_value(true);
}

void Executor::removeReader(ReaderId id) {
  std::lock_guard<std::mutex> take_lock(take_mutex_);
  std::lock_guard<std::mutex> lock(mutex_);
  readers_.erase(id);
  ready_.erase(std::remove(ready_.begin(), ready_.end(), id), ready_.end());
}

void Executor::wake() { wake_.set_trigger_value(true); }

void Executor::shutdown() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutdown_ = true;
  }
  wake_.set_trigger_value(true);
}

bool Executor::ok() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !shutdown_;
}

std::chrono::nanoseconds Executor::runReady() {
  // Clear the trigger before draining: work posted after this point sets it again.
  wake_.set_trigger_value(false);
  std::deque<std::function<void()>> work;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    work.swap(queue_);
  }
  for (auto& item : work) item();
  takeReady();

  std::vector<std::function<void()>> due;
  std::chrono::nanoseconds wait = std::chrono::hours(1);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [id, timer] : timers_) {
      if (!timer.clock->started()) continue;  // sim time: wait for the first /clock
      const std::int64_t now = timer.clock->nowNs();
      if (timer.next_due_ns == 0) timer.next_due_ns = now + timer.period.count();
      if (now >= timer.next_due_ns) {
        due.push_back(timer.callback);
        // Skip missed periods rather than bursting to catch up.
        while (timer.next_due_ns <= now) timer.next_due_ns += timer.period.count();
      }
      if (!timer.clock->isSimTime()) {
        wait = std::min(wait, std::chrono::nanoseconds(timer.next_due_ns - now));
      }
    }
  }
  // Copies: a timer callback may add or remove timers.
  for (auto& callback : due) callback();
  std::lock_guard<std::mutex> lock(mutex_);
  return due.empty() && ready_.empty() && queue_.empty() ? wait : std::chrono::nanoseconds(0);
}

void Executor::takeReady() {
  std::size_t count;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    count = ready_.size();
  }
  for (std::size_t i = 0; i < count; ++i) {
    std::function<void()> work;
    {
      std::lock_guard<std::mutex> take_lock(take_mutex_);
      ReaderId id;
      const Take* take;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (ready_.empty()) return;
        id = ready_.front();
        ready_.pop_front();
        const auto it = readers_.find(id);
        if (it == readers_.end()) continue;
        // Cleared before the take: a sample arriving from now on queues the reader again.
        it->second.queued = false;
        take = &it->second.take;  // stable: only removeReader erases, under take_mutex_
      }
      work = (*take)();
      if (work) {
        // It may hold more: back of the line, so that every ready reader gets a turn.
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = readers_.find(id);
        if (it != readers_.end() && !it->second.queued) {
          it->second.queued = true;
          ready_.push_back(id);
        }
      }
    }
    if (work) work();
  }
}

bool Executor::spinUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (ok() && !done()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) break;
    auto wait = runReady();
    if (done() || !ok()) break;
    wait = std::min<std::chrono::nanoseconds>(wait, deadline - now);
    if (wait.count() > 0) {
      ConditionSeq active;
      wait_set_.wait(active, Duration_t(static_cast<std::int32_t>(wait.count() / 1000000000),
                                        static_cast<std::uint32_t>(wait.count() % 1000000000)));
    }
  }
  return done();
}

void Executor::spin() {
  spinUntil([] { return false; }, std::chrono::hours(24 * 365));
}

}  // namespace orchard_nav::ros
