// Test peer: for every message type, subscribes /echo/in/<type> and republishes each sample
// unchanged on /echo/out/<type>; serves /echo/trigger (std_srvs/Trigger) answering
// "call <n>" with a per-process counter. Ends on SIGTERM/SIGINT or after 60 s.
#include <memory>
#include <vector>

#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/signal_watcher.hpp"
#include "sample_messages.hpp"

using namespace orchard_nav;

int main(int argc, char** argv) {
  ros::SignalWatcher signals;  // before any thread exists
  ros::Context context;
  const ros::ShutdownBinding binding(signals, context.executor());
  ros::NodeOptions options{"echo_peer", "/", ros::parseRosArgs(argc, argv)};
  ros::Node node(context, options);
  node.finishParameters();

  std::vector<std::shared_ptr<void>> keep;
  test::forEachSampleType(
      [&](const std::string& name, const auto& sample) {
        using M = std::decay_t<decltype(sample)>;
        auto pub = node.createPublisher<M>("/echo/out/" + name, ros::Qos::defaults());
        auto sub = node.createSubscription<M>(
            "/echo/in/" + name, ros::Qos::defaults(),
            [pub](const std::shared_ptr<const M>& msg) { pub->publish(*msg); });
        keep.push_back(pub);
        keep.push_back(sub);
      },
      0);
  int calls = 0;
  auto service = node.createService<ros::TriggerService>(
      "/echo/trigger",
      [&](const std_srvs::srv::Trigger_Request&, std_srvs::srv::Trigger_Response& r) {
        r.success(true);
        r.message("call " + std::to_string(++calls));
      });
  node.logger().info("echo peer ready");
  context.executor().spinUntil([] { return false; }, std::chrono::seconds(60));
  return 0;
}
