// Runs test/bridge/js/page_cdr.mjs: the mission page's CDR codec against
// @foxglove/rosmsg2-serialization, with the ros2msg schemas the bridge advertises (written here
// from foxgloveRos2msgSchema(), so the page is checked against exactly what it receives).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../ros/child_process.hpp"
#include "bridge_test_support.hpp"
#include "orchard_nav/bridge/catalog.hpp"

namespace orchard_nav {
namespace {

TEST(BridgePageCodec, PageCdrCodecAgreesWithTheFoxgloveCodec) {
  const std::string dir = test::scratchDir("page_codec");
  nlohmann::json schemas;
  for (const char* type : {"nav_msgs/msg/Odometry", "nav_msgs/msg/Path",
                           "geometry_msgs/msg/PoseArray", "std_msgs/msg/Float32MultiArray",
                           "sensor_msgs/msg/PointCloud2", "std_srvs/srv/Trigger_Response"}) {
    schemas[type] = bridge::foxgloveRos2msgSchema(msgs::builtinTypes(), type);
  }
  std::ofstream(dir + "/schemas.json") << schemas.dump();
  test::ChildProcess node(
      {NODE_PATH, BRIDGE_JS_DIR "/page_cdr.mjs", dir + "/schemas.json", WEB_DIR "/cdr.js"}, {},
      dir + "/out.log");
  const int status = node.wait(std::chrono::seconds(30));
  const std::string out = test::readText(dir + "/out.log");
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(out.find("FAIL"), std::string::npos) << out;
  EXPECT_NE(out.find("ok   encodePoseArray"), std::string::npos) << out;
}

}  // namespace
}  // namespace orchard_nav
