// Late joiners from another DDS vendor (late_reader.c, Cyclone DDS): a /rosout reader started
// after our node logged gets the earlier records, and a /tf_static reader started after the
// sim came up gets the LiDAR's mounting (base_link → os_sensor).
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "child_process.hpp"
#include "domain_lease.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

bool waitFor(const std::function<bool()>& done, milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(milliseconds(50));
  }
  return true;
}

TEST(InteropLateJoiner, ARosoutReaderStartedLaterGetsTheEarlierRecords) {
  test::DomainLease lease;
  ros::Context context(ros::ContextOptions{lease.id(), false, 1u << 20});
  ros::Node node(context, ros::NodeOptions{"late_joiner_talker", "/orchard", {}});
  node.finishParameters();
  node.logger().info("row 3 entered");
  node.logger().warn("obstacle at 1.2 m");
  node.logger().error("lost localisation");
  std::this_thread::sleep_for(milliseconds(500));  // written before anyone listens

  const std::string log = ::testing::TempDir() + "late_reader_rosout.log";
  test::ChildProcess reader({LATE_READER_PATH, "rosout"}, {lease.env()}, log);
  const auto has = [&](const std::string& line) {
    return readFile(log).find(line) != std::string::npos;
  };
  EXPECT_TRUE(waitFor([&] { return has("LOG 40 orchard.late_joiner_talker"); }, seconds(15)))
      << readFile(log);
  const std::string text = readFile(log);
  EXPECT_NE(text.find("LOG 20 orchard.late_joiner_talker"), std::string::npos) << text;
  EXPECT_NE(text.find("row 3 entered"), std::string::npos) << text;
  EXPECT_NE(text.find("LOG 30 orchard.late_joiner_talker"), std::string::npos) << text;
  EXPECT_NE(text.find("obstacle at 1.2 m"), std::string::npos) << text;
  EXPECT_NE(text.find("lost localisation"), std::string::npos) << text;
  EXPECT_EQ(reader.stop(), 0);
}

TEST(InteropLateJoiner, ATfStaticReaderStartedAfterTheSimGetsTheLidarMounting) {
  test::DomainLease lease;
  const std::string sim_log = ::testing::TempDir() + "late_joiner_sim.log";
  test::ChildProcess sim(
      {SIM_PATH, "--ros-args", "--params-file", PARAMS_DIR "/sim.yaml", "-p",
       "world_file:=" PARAMS_DIR "/worlds/open_field.yaml", "-p", "lidar_enabled:=false"},
      {lease.env()}, sim_log);
  // The sim logs its world once /tf_static is written (both happen in its constructor).
  ASSERT_TRUE(
      waitFor([&] { return readFile(sim_log).find("world ") != std::string::npos; }, seconds(15)))
      << readFile(sim_log);
  std::this_thread::sleep_for(milliseconds(500));

  const std::string log = ::testing::TempDir() + "late_reader_tf_static.log";
  test::ChildProcess reader({LATE_READER_PATH, "tf_static"}, {lease.env()}, log);
  // include/orchard_nav/sim/lidar.hpp: the LiDAR at (0.3, 0, 0.9) m, level, frame os_sensor.
  EXPECT_TRUE(waitFor(
      [&] {
        return readFile(log).find(
                   "TF base_link os_sensor 0.300 0.000 0.900 0.000 0.000 0.000 "
                   "1.000") != std::string::npos;
      },
      seconds(15)))
      << readFile(log) << "\n--- sim:\n"
      << readFile(sim_log);
  EXPECT_EQ(reader.stop(), 0);
  EXPECT_EQ(sim.stop(), 0) << readFile(sim_log);
}

}  // namespace
}  // namespace orchard_nav
