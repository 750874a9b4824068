// How live tuning affects control: a track controller process drives a mission (fresh /odom at
// 20 Hz, 40 waypoints ahead) and publishes /cmd_vel on its 10 Hz timer; for PHASE seconds
// nothing else happens, then for PHASE seconds set_parameters changes v_nom and v_align every
// 20 ms (50 Hz, a raw Fast DDS client as `ros2 param set` would send them). Printed per phase:
// the /cmd_vel gaps as received (mean, p99, max), which bound the control-cycle gaps from
// above (they add the DDS delivery jitter), and the set requests' round-trip times.
//
// Usage: bench_live_tuning [PHASE_SECONDS = 10]
#include <stdlib.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

#include "child_process.hpp"
#include "domain_lease.hpp"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "ros2_param_client.hpp"
#include "track_controller_harness.hpp"

namespace {

using namespace orchard_nav;
using Clock = std::chrono::steady_clock;

/// Receive times of /cmd_vel, taken on the DDS listener thread.
class CommandTimes : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    geometry_msgs::msg::Twist twist;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&twist, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      times_.push_back(Clock::now());
      if (twist.linear().x() > 0.0) ++moving_;
    }
  }
  std::vector<Clock::time_point> takeTimes(std::size_t* moving) {
    std::lock_guard<std::mutex> lock(mutex_);
    *moving = moving_;
    moving_ = 0;
    return std::exchange(times_, {});
  }

 private:
  std::mutex mutex_;
  std::vector<Clock::time_point> times_;
  std::size_t moving_ = 0;
};

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

void printGaps(const char* phase, const std::vector<Clock::time_point>& times, std::size_t moving) {
  std::vector<double> gaps;
  for (std::size_t i = 1; i < times.size(); ++i) gaps.push_back(ms(times[i] - times[i - 1]));
  if (gaps.empty()) {
    std::printf("%-22s no /cmd_vel received\n", phase);
    return;
  }
  std::sort(gaps.begin(), gaps.end());
  double sum = 0.0;
  for (double g : gaps) sum += g;
  const double p99 = gaps[std::min(gaps.size() - 1, gaps.size() * 99 / 100)];
  std::printf("%-22s /cmd_vel %4zu (%4zu moving)  gap mean %6.1f ms  p99 %6.1f ms  max %6.1f ms\n",
              phase, times.size(), moving, sum / static_cast<double>(gaps.size()), p99,
              gaps.back());
}

}  // namespace

int main(int argc, char** argv) {
  const double phase_s = argc > 1 ? std::atof(argv[1]) : 10.0;
  const auto phase = std::chrono::milliseconds(static_cast<std::int64_t>(phase_s * 1000.0));
  test::DomainLease lease;
  setenv("ROS_DOMAIN_ID", std::to_string(lease.id()).c_str(), 1);
  test::ChildProcess controller({TRACK_CONTROLLER_PATH}, {}, "/dev/null");

  test::Tester tester(lease.id());
  if (!tester.waitForController(std::chrono::seconds(20))) {
    std::fprintf(stderr, "the track controller did not come up\n");
    return 1;
  }
  test::RawParticipant participant(lease.id());
  CommandTimes listener;
  auto* cmd_reader = participant.reader(participant.topic(
      "rt/cmd_vel",
      eprosima::fastdds::dds::TypeSupport(new geometry_msgs::msg::TwistPubSubType())));
  cmd_reader->set_listener(&listener);
  test::Ros2ParamClient params(participant, "/track_controller");
  if (!params.waitForServices(std::chrono::seconds(20))) {
    std::fprintf(stderr, "no parameter services\n");
    return 1;
  }
  tester.sendWaypoints(40, 0.5f);
  if (!tester.waitForMotion(std::chrono::seconds(5))) {
    std::fprintf(stderr, "the controller does not drive\n");
    return 1;
  }

  std::size_t moving = 0;
  listener.takeTimes(&moving);
  tester.spinFor(phase);
  const auto quiet = listener.takeTimes(&moving);
  printGaps("no parameter changes", quiet, moving);

  std::atomic<bool> done{false};
  std::vector<double> round_trips;
  std::size_t refused = 0;
  std::thread setter([&] {
    auto next = Clock::now();
    for (int i = 0; !done; ++i) {
      rcl_interfaces::srv::SetParameters_Request request;
      rcl_interfaces::msg::Parameter v_nom, v_align;
      v_nom.name("v_nom");
      v_nom.value().type(3);
      v_nom.value().double_value(i % 2 ? 0.6 : 0.55);
      v_align.name("v_align");
      v_align.value().type(3);
      v_align.value().double_value(i % 2 ? 0.25 : 0.2);
      request.parameters({v_nom, v_align});
      const auto sent = Clock::now();
      const auto reply = params.set.call(request, std::chrono::milliseconds(1000));
      round_trips.push_back(ms(Clock::now() - sent));
      if (!reply || reply->results().size() != 2 || !reply->results()[0].successful() ||
          !reply->results()[1].successful()) {
        ++refused;
      }
      next += std::chrono::milliseconds(20);
      std::this_thread::sleep_until(next);
    }
  });
  tester.spinFor(phase);
  done = true;
  setter.join();
  const auto tuned = listener.takeTimes(&moving);
  printGaps("set_parameters 50 Hz", tuned, moving);
  std::sort(round_trips.begin(), round_trips.end());
  if (!round_trips.empty()) {
    std::printf(
        "set_parameters: %zu requests (%zu not answered or refused), round trip p50 "
        "%.1f ms, max %.1f ms\n",
        round_trips.size(), refused, round_trips[round_trips.size() / 2], round_trips.back());
  }
  cmd_reader->set_listener(nullptr);
  return controller.stop() == 0 && refused == 0 ? 0 : 1;
}
