// Foxglove protocol encoding and parsing. Expected bytes are written out by hand from the
// protocol's tables (https://github.com/foxglove/ws-protocol/blob/main/docs/spec.md):
// little-endian integers after a one-byte opcode.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "orchard_nav/bridge/protocol.hpp"

namespace orchard_nav::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;
using nlohmann::json;

TEST(BridgeProtocol, SelectsTheFirstOfferedSubprotocolWeSpeak) {
  EXPECT_EQ(selectSubprotocol({"x", "foxglove.sdk.v1", "foxglove.websocket.v1"}),
            "foxglove.sdk.v1");
  EXPECT_EQ(selectSubprotocol({"foxglove.websocket.v1"}), "foxglove.websocket.v1");
  EXPECT_FALSE(selectSubprotocol({}).has_value());
  EXPECT_FALSE(selectSubprotocol({"foxglove.websocket.v2"}).has_value());
}

TEST(BridgeProtocol, MessageDataFrameLayout) {
  const Bytes payload = {0x00, 0x01, 0x00, 0x00, 0xAB};
  // subscription 0x01020304, timestamp 0x1122334455667788
  const Bytes expected = {0x01, 0x04, 0x03, 0x02, 0x01, 0x88, 0x77, 0x66, 0x55,
                          0x44, 0x33, 0x22, 0x11, 0x00, 0x01, 0x00, 0x00, 0xAB};
  EXPECT_EQ(messageDataFrame(0x01020304u, 0x1122334455667788ull, payload.data(), payload.size()),
            expected);
}

TEST(BridgeProtocol, ServiceCallResponseFrameLayout) {
  const Bytes expected = {0x03, 7, 0, 0, 0, 9, 0, 0, 0, 3, 0, 0, 0, 'c', 'd', 'r', 0xEE};
  EXPECT_EQ(serviceCallResponseFrame(7, 9, "cdr", {0xEE}), expected);
}

TEST(BridgeProtocol, ServerInfoAnnouncesClientPublishServicesAndCdr) {
  const json info = json::parse(serverInfoJson("bridge", "42"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "bridge");
  EXPECT_EQ(info["sessionId"], "42");
  EXPECT_EQ(info["capabilities"], json({"clientPublish", "services"}));
  EXPECT_EQ(info["supportedEncodings"], json({"cdr"}));
  EXPECT_EQ(info["metadata"]["ROS_DISTRO"], "jazzy");
}

TEST(BridgeProtocol, AdvertiseCarriesCdrAndRos2msg) {
  const json a = json::parse(advertiseJson({{3, "/odom", "nav_msgs/msg/Odometry", "text"}}));
  EXPECT_EQ(a["op"], "advertise");
  ASSERT_EQ(a["channels"].size(), 1u);
  const json& c = a["channels"][0];
  EXPECT_EQ(c["id"], 3);
  EXPECT_EQ(c["topic"], "/odom");
  EXPECT_EQ(c["encoding"], "cdr");
  EXPECT_EQ(c["schemaName"], "nav_msgs/msg/Odometry");
  EXPECT_EQ(c["schema"], "text");
  EXPECT_EQ(c["schemaEncoding"], "ros2msg");
}

TEST(BridgeProtocol, AdvertiseServicesGivesBothSchemaForms) {
  const json a =
      json::parse(advertiseServicesJson({{1, "/track_controller/start", "std_srvs/srv/Trigger", "",
                                          "bool "
                                          "success"}}));
  const json& s = a["services"][0];
  EXPECT_EQ(s["type"], "std_srvs/srv/Trigger");
  EXPECT_EQ(s["responseSchema"], "bool success");
  EXPECT_EQ(s["response"]["schemaName"], "std_srvs/srv/Trigger_Response");
  EXPECT_EQ(s["request"]["encoding"], "cdr");
  EXPECT_EQ(s["request"]["schemaEncoding"], "ros2msg");
}

TEST(BridgeProtocol, StatusOfInvalidUtf8IsStillValidJson) {
  const std::string message = std::string("bad \xff\xfe bytes");
  const json s = json::parse(statusJson(StatusLevel::kError, message));
  EXPECT_EQ(s["level"], 2);
  EXPECT_EQ(s["op"], "status");
}

TEST(BridgeProtocol, ParsesSubscribe) {
  const auto m = parseClientText(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})");
  const auto& s = std::get<Subscribe>(m);
  ASSERT_EQ(s.subscriptions.size(), 2u);
  EXPECT_EQ(s.subscriptions[1].subscription_id, 1u);
  EXPECT_EQ(s.subscriptions[1].channel_id, 5u);
}

TEST(BridgeProtocol, ParsesClientAdvertiseAndUnadvertise) {
  const auto a = std::get<ClientAdvertise>(parseClientText(
      R"({"op":"advertise","channels":[{"id":2,"topic":"/waypoints","encoding":"cdr",)"
      R"("schemaName":"geometry_msgs/msg/PoseArray","schema":"ignored"}]})"));
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].channel_id, 2u);
  EXPECT_EQ(a.channels[0].schema_name, "geometry_msgs/msg/PoseArray");
  const auto u =
      std::get<ClientUnadvertise>(parseClientText(R"({"op":"unadvertise","channelIds":[2,4]})"));
  EXPECT_EQ(u.channel_ids, (std::vector<std::uint32_t>{2, 4}));
}

TEST(BridgeProtocol, UnknownOpIsReportedByName) {
  const auto m = parseClientText(R"({"op":"getParameters","parameterNames":[]})");
  EXPECT_EQ(std::get<UnsupportedOp>(m).op, "getParameters");
}

TEST(BridgeProtocol, MalformedTextThrowsProtocolError) {
  for (
      const char* text :
      {"", "{", "not json", "[1,2]", "42", R"({"no_op":1})", R"({"op":5})", R"({"op":"subscribe"})",
       R"({"op":"subscribe","subscriptions":{}})", R"({"op":"subscribe","subscriptions":[1]})",
       R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
       R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
       R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})",
       R"({"op":"unsubscribe","subscriptionIds":["a"]})",
       R"({"op":"advertise","channels":[{"id":1,"topic":7,"encoding":"cdr","schemaName":"x"}]})"}) {
    EXPECT_THROW(parseClientText(text), ProtocolError) << text;
  }
}

TEST(BridgeProtocol, DeeplyNestedJsonIsRefusedWithoutRecursing) {
  // 200000 levels: a recursive parser, printer or destructor would overflow the stack.
  const std::size_t depth = 200000;
  const std::string nested = std::string(depth, '[') + std::string(depth, ']');
  EXPECT_THROW(parseClientText(nested), ProtocolError);
  try {
    parseClientText(R"({"op":"subscribe","subscriptions":[{"id":)" + nested +
                    R"(,"channelId":1}]})");
    ADD_FAILURE() << "expected a ProtocolError";
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("got array"), std::string::npos) << e.what();
  }
}

TEST(BridgeProtocol, ParsesClientMessageData) {
  const Bytes frame = {0x01, 0x02, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x7F};
  const auto m = std::get<ClientMessageData>(parseClientBinary(frame.data(), frame.size()));
  EXPECT_EQ(m.channel_id, 2u);
  EXPECT_EQ(m.payload, (Bytes{0x00, 0x01, 0x00, 0x00, 0x7F}));
}

TEST(BridgeProtocol, ParsesServiceCallRequest) {
  const Bytes frame = {0x02, 1, 0, 0, 0, 0x10, 0, 0, 0, 3, 0, 0, 0, 'c', 'd', 'r', 0, 1, 0, 0};
  const auto m = std::get<ServiceCallRequest>(parseClientBinary(frame.data(), frame.size()));
  EXPECT_EQ(m.service_id, 1u);
  EXPECT_EQ(m.call_id, 16u);
  EXPECT_EQ(m.encoding, "cdr");
  EXPECT_EQ(m.payload, (Bytes{0, 1, 0, 0}));
}

TEST(BridgeProtocol, TruncatedOrUnknownBinaryThrowsProtocolError) {
  const std::vector<Bytes> bad = {
      {},                                                           // no opcode
      {0x01, 0x02, 0x00},                                           // channel id cut
      {0x02, 1, 0, 0, 0, 2, 0},                                     // call id cut
      {0x02, 1, 0, 0, 0, 2, 0, 0, 0, 9, 0},                         // encoding length cut
      {0x02, 1, 0, 0, 0, 2, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 'c'},  // encoding past the end
      {0x09, 0, 0, 0, 0},                                           // unknown opcode
  };
  for (const Bytes& b : bad) EXPECT_THROW(parseClientBinary(b.data(), b.size()), ProtocolError);
}

}  // namespace
}  // namespace orchard_nav::bridge
