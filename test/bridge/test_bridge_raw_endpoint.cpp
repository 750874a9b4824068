// ros::RawPublisher / ros::RawSubscription (the bridge's pass-through endpoints) against the
// typed ones, over DDS between two participants of this process: bytes written raw arrive as the
// typed message, a typed message arrives raw as exactly its CDR serialization. Also
// bridge::cdrProblem() against Fast CDR's own serialization of the generated types.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "../ros/child_process.hpp"
#include "orchard_nav/bridge/cdr_check.hpp"
#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/raw_endpoint.hpp"

namespace orchard_nav {
namespace {

using std::chrono::seconds;

template <typename Message>
std::vector<std::uint8_t> serialize(const Message& message) {
  typename ros::MessageTraits<Message>::PubSubType type;
  auto& m = const_cast<Message&>(message);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  EXPECT_TRUE(type.serialize(&m, &payload));
  return {payload.data, payload.data + payload.length};
}

template <typename Message>
std::string cdrProblemOf(const Message& message) {
  const auto bytes = serialize(message);
  return bridge::cdrProblem(msgs::builtinTypes(), ros::MessageTraits<Message>::kName, bytes.data(),
                            bytes.size());
}

TEST(BridgeRawEndpoint, CdrCheckAcceptsWhatFastCdrWrites) {
  nav_msgs::msg::Odometry odom;
  odom.header().frame_id("odo");  // odd lengths move every later alignment
  odom.child_frame_id("base_link_x");
  odom.pose().covariance()[35] = 1.0;
  EXPECT_EQ(cdrProblemOf(odom), "");

  sensor_msgs::msg::PointCloud2 cloud;
  cloud.header().frame_id("os_sensor");
  for (const char* name : {"x", "y", "z", "intensity"}) {
    sensor_msgs::msg::PointField f;
    f.name(name);
    f.datatype(7);
    f.count(1);
    cloud.fields().push_back(f);
  }
  cloud.data(std::vector<std::uint8_t>(13 * 16, 1));  // 13 points, not a multiple of 4 or 8
  EXPECT_EQ(cdrProblemOf(cloud), "");

  nav_msgs::msg::Path path;
  path.poses().resize(3);
  path.poses()[1].header().frame_id("a");
  EXPECT_EQ(cdrProblemOf(path), "");

  tf2_msgs::msg::TFMessage tf;
  tf.transforms().resize(2);
  tf.transforms()[0].child_frame_id("base_link");
  EXPECT_EQ(cdrProblemOf(tf), "");

  std_msgs::msg::Float32MultiArray empty, speeds;
  speeds.data({0.5f, 0.0f, 0.25f});
  std_msgs::msg::MultiArrayDimension dim;
  dim.label("wp");
  speeds.layout().dim().push_back(dim);
  EXPECT_EQ(cdrProblemOf(empty), "");
  EXPECT_EQ(cdrProblemOf(speeds), "");

  std_srvs::srv::Trigger_Response reply;
  reply.success(true);
  reply.message("started");
  EXPECT_EQ(cdrProblemOf(reply), "");

  // Cut anywhere inside, Fast CDR's bytes are refused.
  const auto bytes = serialize(odom);
  for (std::size_t n = 4; n + 4 <= bytes.size(); n += 7) {
    EXPECT_NE(bridge::cdrProblem(msgs::builtinTypes(), "nav_msgs/msg/Odometry", bytes.data(), n),
              "")
        << n;
  }
}

geometry_msgs::msg::Twist sampleTwist() {
  geometry_msgs::msg::Twist t;
  t.linear().x(0.625);
  t.angular().z(-1.5);
  return t;
}

struct Peer {
  explicit Peer(int domain, const char* name)
      : context(ros::ContextOptions{domain, false, 1u << 20}),
        node(context, ros::NodeOptions{name, "/", {}}) {
    node.finishParameters();
    // Conditions on the other participant's endpoints do not wake this executor: re-check
    // them every 20 ms.
    tick = node.createTimer(std::chrono::milliseconds(20), [] {});
  }
  ros::Context context;
  ros::Node node;
  std::unique_ptr<ros::Timer> tick;
};

TEST(BridgeRawEndpoint, RawBytesArriveAsTheTypedMessage) {
  const int domain = test::testDomainId(63);
  Peer raw_side(domain, "raw_side"), typed_side(domain, "typed_side");
  std::shared_ptr<const geometry_msgs::msg::Twist> received;
  auto sub = typed_side.node.createSubscription<geometry_msgs::msg::Twist>(
      "/cmd_vel", ros::Qos::defaults(),
      [&](const std::shared_ptr<const geometry_msgs::msg::Twist>& m) { received = m; });
  ros::RawPublisher pub(raw_side.context, "/", "raw_side", "rt/cmd_vel", "geometry_msgs/msg/Twist",
                        ros::Qos::defaults());
  // Matching needs the same mangled type name and compatible QoS.
  ASSERT_TRUE(typed_side.context.executor().spinUntil(
      [&] { return sub->matchedPublishers() > 0 && pub.matchedSubscriptions() > 0; }, seconds(10)));
  const auto bytes = serialize(sampleTwist());
  ASSERT_TRUE(pub.publish(bytes.data(), bytes.size()));
  ASSERT_TRUE(
      typed_side.context.executor().spinUntil([&] { return received != nullptr; }, seconds(10)));
  EXPECT_EQ(received->linear().x(), 0.625);
  EXPECT_EQ(received->angular().z(), -1.5);
}

TEST(BridgeRawEndpoint, TypedMessageArrivesAsItsCdrBytes) {
  const int domain = test::testDomainId(64);
  Peer raw_side(domain, "raw_side"), typed_side(domain, "typed_side");
  std::mutex mutex;
  std::shared_ptr<const ros::SerializedMessage> received;
  ros::RawSubscription sub(raw_side.context, "/", "raw_side", "rt/cmd_vel",
                           "geometry_msgs/msg/Twist", ros::Qos::sensorData(),
                           [&](const std::shared_ptr<const ros::SerializedMessage>& m) {
                             std::lock_guard<std::mutex> lock(mutex);  // DDS listener thread
                             received = m;
                           });
  auto pub =
      typed_side.node.createPublisher<geometry_msgs::msg::Twist>("/cmd_vel", ros::Qos::defaults());
  const auto has = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return received != nullptr;
  };
  ASSERT_TRUE(typed_side.context.executor().spinUntil(
      [&] {
        pub->publish(sampleTwist());
        return has();
      },
      seconds(10)));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(received->bytes, serialize(sampleTwist()));
  // 4-byte header + 6 float64 (no padding: the body starts 8-aligned) = 52 bytes.
  EXPECT_EQ(received->bytes.size(), 52u);
  EXPECT_GT(received->source_timestamp_ns, 0);
}

TEST(BridgeRawEndpoint, RefusesBytesWithoutACdrHeaderAndUnknownTypes) {
  Peer side(test::testDomainId(65), "raw_side");
  ros::RawPublisher pub(side.context, "/", "raw_side", "rt/x", "geometry_msgs/msg/Twist",
                        ros::Qos::defaults());
  const std::vector<std::uint8_t> no_header = {7, 7, 0, 0, 1};
  EXPECT_FALSE(pub.publish(no_header.data(), no_header.size()));
  EXPECT_FALSE(pub.publish(no_header.data(), 2));
  EXPECT_FALSE(ros::checkCdrEncapsulation(no_header.data(), no_header.size()).empty());
  const std::vector<std::uint8_t> le = {0, 1, 0, 0};
  EXPECT_TRUE(ros::checkCdrEncapsulation(le.data(), le.size()).empty());
  EXPECT_THROW(ros::RawTopicType("geometry_msgs/msg/NoSuchType"), std::out_of_range);
}

TEST(BridgeRawEndpoint, RawAndTypedEndpointsOfOneTypeCannotShareAContext) {
  Peer side(test::testDomainId(66), "mixed");
  auto typed = side.node.createPublisher<geometry_msgs::msg::Twist>("/a", ros::Qos::defaults());
  EXPECT_THROW(ros::RawPublisher(side.context, "/", "mixed", "rt/b", "geometry_msgs/msg/Twist",
                                 ros::Qos::defaults()),
               std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav
