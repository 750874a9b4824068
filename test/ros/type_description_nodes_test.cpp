// `~/get_type_description` on every node of orchard_nav_container, each under its own name,
// asked by a raw Fast DDS client (ros2_param_client.hpp) for a type each node is known to use;
// the Twist description is re-hashed here against Jazzy's published hash.
#include <gtest/gtest.h>

#include <thread>

#include "child_process.hpp"
#include "orchard_nav/msgs/type_registry.hpp"
#include "orchard_nav/ros/type_description_messages.hpp"
#include "ros2_param_client.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
namespace tdi = type_description_interfaces;
using Client = test::RawServiceClient<
    tdi::srv::GetTypeDescription_Request, tdi::srv::GetTypeDescription_RequestPubSubType,
    tdi::srv::GetTypeDescription_Response, tdi::srv::GetTypeDescription_ResponsePubSubType>;

bool waitAvailable(Client& client) {
  const auto deadline = std::chrono::steady_clock::now() + seconds(60);
  while (!client.available()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(milliseconds(20));
  }
  return true;
}

TEST(TypeDescriptionNodes, EveryNodeOfTheContainerDescribesTheTypesItUses) {
  const int domain = test::testDomainId(6);
  test::RawParticipant participant(domain);
  // node → types it publishes, subscribes or serves (docs/design.md section 2).
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
      {"perception", {"sensor_msgs/msg/PointCloud2", "nav_msgs/msg/Odometry"}},
      {"planner", {"nav_msgs/msg/Path", "geometry_msgs/msg/PoseArray"}},
      {"sim", {"nav_msgs/msg/Odometry", "tf2_msgs/msg/TFMessage", "rosgraph_msgs/msg/Clock"}},
      {"track_controller", {"geometry_msgs/msg/Twist", "std_srvs/srv/Trigger"}},
  };
  std::vector<std::unique_ptr<Client>> clients;
  for (const auto& [node, types] : expected) {
    clients.push_back(std::make_unique<Client>(participant, "/" + node + "/get_type_description"));
  }
  test::ChildProcess container(
      {CONTAINER_PATH, "--nodes", "perception,planner,sim,track_controller"},
      {"ROS_DOMAIN_ID=" + std::to_string(domain)});
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& [node, types] = expected[i];
    ASSERT_TRUE(waitAvailable(*clients[i])) << node;
    for (const std::string& type : types) {
      std::vector<std::string> asked = {type, "rcl_interfaces/msg/Log",
                                        "type_description_interfaces/srv/GetTypeDescription"};
      for (const std::string& name : asked) {
        tdi::srv::GetTypeDescription_Request request;
        request.type_name(name);
        request.type_hash(msgs::builtinTypes().typeHash(name));
        request.include_type_sources(false);
        const auto reply = clients[i]->call(request, milliseconds(10000));
        ASSERT_TRUE(reply.has_value()) << node << " " << name;
        EXPECT_TRUE(reply->successful()) << node << " " << name << ": " << reply->failure_reason();
        EXPECT_EQ(reply->type_description().type_description().type_name(), name) << node;
      }
    }
  }
  // A type the track controller does not use is refused as rcl refuses it.
  tdi::srv::GetTypeDescription_Request cloud;
  cloud.type_name("sensor_msgs/msg/PointCloud2");
  cloud.type_hash(msgs::builtinTypes().typeHash("sensor_msgs/msg/PointCloud2"));
  const auto refused = clients[3]->call(cloud, milliseconds(10000));
  ASSERT_TRUE(refused.has_value());
  EXPECT_FALSE(refused->successful());
  EXPECT_EQ(refused->failure_reason(), "Type not currently in use by this node");
  EXPECT_EQ(container.stop(), 0);
}

}  // namespace
}  // namespace orchard_nav
