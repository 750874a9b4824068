// Catalog: ids in parameter order, schemas from the message registry, and a clear
// std::invalid_argument naming the parameter for every inconsistent configuration.
#include <gtest/gtest.h>

#include "orchard_nav/bridge/catalog.hpp"

namespace orchard_nav::bridge {
namespace {

BridgeParameters valid() {
  BridgeParameters p;
  p.topics = {"/odom", "/local_plan"};
  p.topic_types = {"nav_msgs/msg/Odometry", "nav_msgs/msg/Path"};
  p.topic_qos = {"best_effort", "reliable"};
  p.client_publish_topics = {"/waypoints"};
  p.client_publish_types = {"geometry_msgs/msg/PoseArray"};
  p.trigger_services = {"/track_controller/start", "/track_controller/stop"};
  return p;
}

std::string errorOf(const BridgeParameters& p) {
  try {
    p.validate(msgs::builtinTypes());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BridgeCatalog, IdsFollowParameterOrderAndSchemasComeFromTheRegistry) {
  const Catalog c(valid(), msgs::builtinTypes());
  ASSERT_EQ(c.topics().size(), 2u);
  EXPECT_EQ(c.topics()[0].channel.id, 1u);
  EXPECT_EQ(c.topics()[1].channel.id, 2u);
  EXPECT_EQ(c.topics()[1].qos, TopicQos::kReliable);
  // The ros2msg text of Odometry names its nested types after '=' separator lines, as
  // written in the fields (std_msgs/Header, not std_msgs/msg/Header).
  const std::string& schema = c.topics()[0].channel.schema;
  EXPECT_NE(schema.find("geometry_msgs/PoseWithCovariance pose"), std::string::npos);
  EXPECT_NE(schema.find(std::string(80, '=') + "\nMSG: std_msgs/Header\n"), std::string::npos);
  EXPECT_NE(schema.find("\nMSG: geometry_msgs/Pose\n"), std::string::npos);
  EXPECT_EQ(schema.find("/msg/"), std::string::npos);
  EXPECT_EQ(c.topicByChannel(2)->channel.topic, "/local_plan");
  EXPECT_EQ(c.topicByChannel(0), nullptr);
  EXPECT_EQ(c.topicByChannel(3), nullptr);
  EXPECT_EQ(c.publishableIndex("/waypoints"), 0u);
  EXPECT_FALSE(c.publishableIndex("/cmd_vel").has_value());
  ASSERT_EQ(c.services().size(), 2u);
  EXPECT_EQ(c.services()[1].id, 2u);
  EXPECT_EQ(c.services()[1].type, "std_srvs/srv/Trigger");
  EXPECT_NE(c.services()[1].response_schema.find("bool success"), std::string::npos);
  EXPECT_EQ(c.serviceIndex(2), 1u);
  EXPECT_FALSE(c.serviceIndex(3).has_value());
}

TEST(BridgeCatalog, QosNames) {
  EXPECT_EQ(topicQosFromString("latched"), TopicQos::kLatched);
  EXPECT_EQ(toString(TopicQos::kBestEffort), "best_effort");
  EXPECT_THROW(topicQosFromString("transient_local"), std::invalid_argument);
}

TEST(BridgeCatalog, InconsistentParametersNameTheField) {
  auto p = valid();
  p.topic_types.pop_back();
  EXPECT_NE(errorOf(p).find("topic_types has 1 entries but topics has 2"), std::string::npos);
  p = valid();
  p.topic_qos[1] = "fast";
  EXPECT_NE(errorOf(p).find("topic_qos: 'fast'"), std::string::npos);
  p = valid();
  p.topic_types[0] = "nav_msgs/msg/NoSuchType";
  EXPECT_NE(errorOf(p).find("topic_types: 'nav_msgs/msg/NoSuchType'"), std::string::npos);
  p = valid();
  p.topics[1] = "/odom";
  EXPECT_NE(errorOf(p).find("'/odom' is listed twice"), std::string::npos);
  p = valid();
  p.topics[0] = "odom";
  EXPECT_NE(errorOf(p).find("topics: 'odom' is not an absolute ROS name"), std::string::npos);
  p = valid();
  p.client_publish_types = {};
  EXPECT_NE(errorOf(p).find("client_publish_types has 0 entries"), std::string::npos);
  p = valid();
  p.trigger_services = {"/a/"};
  EXPECT_NE(errorOf(p).find("trigger_services"), std::string::npos);
  p = valid();
  p.max_message_bytes = 10;
  EXPECT_NE(errorOf(p).find("max_message_bytes"), std::string::npos);
  EXPECT_EQ(errorOf(valid()), "(no error)");
}

}  // namespace
}  // namespace orchard_nav::bridge
