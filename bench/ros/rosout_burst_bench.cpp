// bench_ros_rosout_burst: does a burst of warnings delay a control cycle when every record also
// goes to /rosout? A node runs a 100 Hz timer (the control cycle) for `kCycles` cycles; every
// `kBurstEvery`-th cycle logs `kBurstSize` warnings from inside the callback. A second
// participant of the process holds a matched reliable, transient-local /rosout reader, so
// every record really crosses the wire. Console output is off (--disable-stdout-logs) to
// measure the /rosout path alone. Printed: the time the burst took inside the callback, the
// per-record cost, the lateness of a cycle (its start minus the previous one's, minus the
// period) after a burst against the others, and for
// contrast the same burst written straight to the DDS writer (what a synchronous /rosout would
// cost the caller). Run: build/bench/ros/bench_ros_rosout_burst
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "domain_lease.hpp"
#include "orchard_nav/ros/log_message.hpp"
#include "orchard_nav/ros/node.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using orchard_nav::ros::Context;
using orchard_nav::ros::ContextOptions;
using orchard_nav::ros::Node;
using orchard_nav::ros::NodeOptions;
using orchard_nav::ros::parseRosArgs;
using orchard_nav::ros::Qos;

constexpr int kCycles = 400;
constexpr int kBurstEvery = 50;
constexpr int kBurstSize = 500;
constexpr auto kPeriod = std::chrono::milliseconds(10);

double micros(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main() {
  orchard_nav::test::DomainLease lease;
  Context context(ContextOptions{lease.id(), false, 8u << 20});
  Context reader_context(ContextOptions{lease.id(), false, 8u << 20});
  Node node(context,
            NodeOptions{"burst_bench", "/", parseRosArgs({"--ros-args", "--disable-stdout-logs"})});
  node.finishParameters();
  Node reader_node(
      reader_context,
      NodeOptions{"burst_reader", "/", parseRosArgs({"--ros-args", "--disable-rosout-logs"})});
  reader_node.finishParameters();
  std::atomic<int> received{0};
  auto reader = reader_node.createSubscription<rcl_interfaces::msg::Log>(
      "/rosout", Qos::rosout(),
      [&](const std::shared_ptr<const rcl_interfaces::msg::Log>&) { ++received; });
  std::thread reader_spin([&] { reader_context.executor().spin(); });
  while (reader->matchedPublishers() == 0) std::this_thread::sleep_for(kPeriod);

  std::vector<double> burst_us, lateness_after_burst_us, lateness_other_us;
  int cycle = 0;
  bool previous_was_burst = false;
  Clock::time_point previous_start{};
  auto timer = node.createTimer(kPeriod, [&] {
    // Lateness: how much longer than one period since the previous cycle started.
    const Clock::time_point now = Clock::now();
    if (cycle > 0) {
      const double late = micros(now - previous_start) - micros(kPeriod);
      (previous_was_burst ? lateness_after_burst_us : lateness_other_us).push_back(late);
    }
    previous_start = now;
    previous_was_burst = false;
    if (++cycle % kBurstEvery == 0) {
      const Clock::time_point t0 = Clock::now();
      for (int i = 0; i < kBurstSize; ++i)
        node.logger().warn("obstacle too close, record " + std::to_string(i));
      burst_us.push_back(micros(Clock::now() - t0));
      previous_was_burst = true;
    }
    if (cycle >= kCycles) context.executor().shutdown();
  });
  context.executor().spin();

  // The same burst written straight to a /rosout writer on the calling thread.
  auto direct = node.createPublisher<rcl_interfaces::msg::Log>("/rosout", Qos::rosout());
  while (direct->matchedSubscriptions() == 0) std::this_thread::sleep_for(kPeriod);
  std::vector<double> direct_us;
  for (int b = 0; b < kCycles / kBurstEvery; ++b) {
    rcl_interfaces::msg::Log log;
    log.level(30);
    log.name("burst_bench");
    const Clock::time_point t0 = Clock::now();
    for (int i = 0; i < kBurstSize; ++i) {
      log.msg("obstacle too close, record " + std::to_string(i));
      direct->publish(log);
    }
    direct_us.push_back(micros(Clock::now() - t0));
    std::this_thread::sleep_for(kPeriod);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  reader_context.executor().shutdown();
  reader_spin.join();

  std::printf("bursts of %d warnings every %d cycles of a %lld ms timer, %d cycles\n", kBurstSize,
              kBurstEvery, static_cast<long long>(kPeriod.count()), kCycles);
  std::printf(
      "burst inside the callback (queued for /rosout): median %.0f us, max %.0f us "
      "(%.2f us per record)\n",
      percentile(burst_us, 0.5), percentile(burst_us, 1.0), percentile(burst_us, 0.5) / kBurstSize);
  std::printf("same burst written to the DDS writer on the caller: median %.0f us, max %.0f us\n",
              percentile(direct_us, 0.5), percentile(direct_us, 1.0));
  std::printf("cycle lateness, cycle after a burst: median %.0f us, max %.0f us\n",
              percentile(lateness_after_burst_us, 0.5), percentile(lateness_after_burst_us, 1.0));
  std::printf("cycle lateness, other cycles:        median %.0f us, p99 %.0f us, max %.0f us\n",
              percentile(lateness_other_us, 0.5), percentile(lateness_other_us, 0.99),
              percentile(lateness_other_us, 1.0));
  std::printf("records received by the /rosout reader: %d of %d\n", received.load(),
              2 * (kCycles / kBurstEvery) * kBurstSize);
  return 0;
}
