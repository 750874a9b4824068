// ros_discovery_info as `ros2 node list` reads it: another participant receives a snapshot
// naming our nodes with the GIDs of their readers and writers.
#include <gtest/gtest.h>

#include <algorithm>

#include "child_process.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav {
namespace {

bool contains(const std::vector<rmw_dds_common::msg::Gid>& list, const ros::Gid& gid) {
  return std::any_of(list.begin(), list.end(), [&](const rmw_dds_common::msg::Gid& g) {
    return std::equal(gid.begin(), gid.end(), g.data().begin());
  });
}

TEST(DiscoveryInfo, ListsNodeNamesWithTheirEndpointGids) {
  const int domain = test::testDomainId(2);
  ros::Context ours(ros::ContextOptions{domain, false, 1u << 20});
  ros::Node planner(ours, ros::NodeOptions{"planner", "/robot1", {}});
  planner.finishParameters();
  auto pub = planner.createPublisher<nav_msgs::msg::Path>("local_plan", ros::Qos::defaults());
  auto sub = planner.createSubscription<nav_msgs::msg::Odometry>("/odom", ros::Qos::sensorData(),
                                                                 [](const auto&) {});
  ros::Node controller(ours, ros::NodeOptions{"track_controller", "/robot1", {}});
  controller.finishParameters();
  auto cmd = controller.createPublisher<geometry_msgs::msg::Twist>("cmd_vel", ros::Qos::defaults());
  EXPECT_EQ(pub->topicName(), "rt/robot1/local_plan");

  ros::Context theirs(ros::ContextOptions{domain, false, 1u << 20});
  rmw_dds_common::msg::ParticipantEntitiesInfo latest;
  bool received = false;
  // Depth 8, not rmw's 1: the type is keyless, so one KEEP_LAST history holds the snapshots of
  // every writer, and the observer's own context writes one too. rmw takes each sample in its
  // listener; our executor takes them on the spinning thread, so a depth-1 reader could lose
  // ours behind the observer's empty snapshot before it is taken.
  ros::Subscription<rmw_dds_common::msg::ParticipantEntitiesInfo> graph(
      theirs, "/", "observer", "ros_discovery_info", ros::Qos::latched(8),
      [&](const std::shared_ptr<const rmw_dds_common::msg::ParticipantEntitiesInfo>& msg) {
        if (msg->node_entities_info_seq().size() == 2) {
          latest = *msg;
          received = true;
        }
      });
  // The snapshot with both nodes and all their endpoints (transient local: late joiners get
  // it): each node's /rosout writer, its parameter interface (six service reply writers and
  // request readers, and the /parameter_events writer) and ~/get_type_description's reply
  // writer and request reader.
  constexpr std::size_t kLayerWriters = 7 + 1, kLayerReaders = 6 + 1;
  const auto complete = [&] {
    if (!received) return false;
    const auto& nodes = latest.node_entities_info_seq();
    return nodes[0].writer_gid_seq().size() + nodes[1].writer_gid_seq().size() ==
           2 + 2 + 2 * kLayerWriters;
  };
  theirs.executor().spinUntil(complete, std::chrono::seconds(10));
  ASSERT_TRUE(complete());

  const ros::Gid participant = ros::toGid(ours.participant().guid());
  EXPECT_TRUE(std::equal(participant.begin(), participant.end(), latest.gid().data().begin()));
  for (const auto& node : latest.node_entities_info_seq()) {
    EXPECT_EQ(node.node_namespace().to_string(), "/robot1");
    if (node.node_name().to_string() == "planner") {
      EXPECT_TRUE(contains(node.writer_gid_seq(), pub->gid()));
      EXPECT_TRUE(contains(node.reader_gid_seq(), sub->gid()));
    } else {
      EXPECT_EQ(node.node_name().to_string(), "track_controller");
      EXPECT_TRUE(contains(node.writer_gid_seq(), cmd->gid()));
      EXPECT_EQ(node.reader_gid_seq().size(), kLayerReaders);
    }
  }
  // The GID is the endpoint's GUID: prefix of the participant, then the entity id.
  EXPECT_TRUE(std::equal(participant.begin(), participant.begin() + 12, pub->gid().begin()));
}

}  // namespace
}  // namespace orchard_nav
