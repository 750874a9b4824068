// orchard_nav_test_odom_relay: the localisation source of the fault tests as a process of its
// own. It republishes every nav_msgs/Odometry of /sim/odom (the simulator's odometry, remapped
// there) unchanged on /odom, so that a test can kill -9 "the odometry" while the simulated
// robot, its ground truth and the other nodes keep running. Ends on SIGTERM/SIGINT.
#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/signal_watcher.hpp"

using namespace orchard_nav;

int main(int argc, char** argv) {
  ros::SignalWatcher signals;  // before any thread exists
  ros::Context context;
  const ros::ShutdownBinding binding(signals, context.executor());
  ros::Node node(context, ros::NodeOptions{"odom_relay", "/", ros::parseRosArgs(argc, argv)});
  node.finishParameters();
  // The QoS of the sim's /odom writer: reliable, keep last 10.
  auto pub = node.createPublisher<nav_msgs::msg::Odometry>("/odom", ros::Qos::defaults(10));
  auto sub = node.createSubscription<nav_msgs::msg::Odometry>(
      "/sim/odom", ros::Qos::bestEffortLatest(),
      [pub](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) { pub->publish(*m); });
  node.logger().info("relaying /sim/odom to /odom");
  context.executor().spin();
  return 0;
}
