// `~/get_type_description` asked by a foreign DDS implementation: a Cyclone DDS C client
// (cyclone_type_description_client.c, idlc's types from our IDL with the ROS 2 wire names)
// calls a node of our layer and prints the reply, which is checked here against Jazzy's
// published Twist hash inputs (type, referenced types, field ids) and rcl's failure reason.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "orchard_nav/msgs/type_registry.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav {
namespace {

using namespace std::chrono_literals;

class CycloneTypeDescriptionTest : public ::testing::Test {
 protected:
  CycloneTypeDescriptionTest() {
    node_.finishParameters();
    twist_ = node_.createPublisher<geometry_msgs::msg::Twist>("/cmd_vel", ros::Qos::defaults());
    spinner_ = std::thread([this] { context_.executor().spin(); });
  }
  ~CycloneTypeDescriptionTest() override {
    context_.executor().shutdown();
    spinner_.join();
  }

  // Runs the client to its end and returns its output.
  std::string ask(const std::string& type_name, const std::string& hash, int& status) {
    const std::string log = ::testing::TempDir() + "orchard_nav_cyclone_type_description_" +
                            std::to_string(getpid()) + ".log";
    test::ChildProcess client(
        {CYCLONE_TYPE_DESCRIPTION_CLIENT_PATH, "/type_probe/get_type_description", type_name, hash},
        {"ROS_DOMAIN_ID=" + std::to_string(domain_)}, log);
    status = client.wait(60s);
    if (status == -1) status = client.stop();
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  int domain_ = test::testDomainId(5);
  ros::Context context_{ros::ContextOptions{domain_, false, 1u << 20}};
  ros::Node node_{context_, ros::NodeOptions{"type_probe", "/", {}}};
  std::shared_ptr<ros::Publisher<geometry_msgs::msg::Twist>> twist_;
  std::thread spinner_;
};

TEST_F(CycloneTypeDescriptionTest, CycloneClientGetsTheDescriptionOfAPublishedType) {
  int status = -1;
  const std::string out = ask("geometry_msgs/msg/Twist",
                              msgs::builtinTypes().typeHash("geometry_msgs/msg/Twist"), status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("REPLY successful=1 type=geometry_msgs/msg/Twist referenced=1 sources=2 "),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("REFERENCED geometry_msgs/msg/Vector3 3\n"), std::string::npos) << out;
  // Twist's two fields: nested type (1), no capacity, no default.
  EXPECT_NE(out.find("FIELD linear 1 0 \n"), std::string::npos) << out;
  EXPECT_NE(out.find("FIELD angular 1 0 \n"), std::string::npos) << out;
}

TEST_F(CycloneTypeDescriptionTest, CycloneClientGetsRclsReasonForAnUnusedType) {
  int status = -1;
  const std::string out =
      ask("nav_msgs/msg/Path", msgs::builtinTypes().typeHash("nav_msgs/msg/Path"), status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("REPLY successful=0 type= referenced=0 sources=0 "
                     "reason=Type not currently in use by this node\n"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace orchard_nav
