// ClientSession against a recording SessionActions: every reply and every request to the
// server is checked, including that bad input changes nothing and is answered with an error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "orchard_nav/bridge/session.hpp"

namespace orchard_nav::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;
using nlohmann::json;

struct Recorder : SessionActions {
  void sendText(const std::string& text) override { texts.push_back(json::parse(text)); }
  void sendBinary(std::vector<std::uint8_t> frame) override { binaries.push_back(frame); }
  void channelWanted(std::uint32_t c) override { wanted.push_back(c); }
  void channelReleased(std::uint32_t c) override { released.push_back(c); }
  bool publish(std::size_t index, const Bytes& cdr) override {
    published.emplace_back(index, cdr);
    return publish_ok;
  }
  void callService(std::uint32_t s, std::uint32_t c, const Bytes&) override {
    calls.emplace_back(s, c);
  }
  std::vector<json> texts;
  std::vector<Bytes> binaries;
  std::vector<std::uint32_t> wanted, released;
  std::vector<std::pair<std::size_t, Bytes>> published;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> calls;
  bool publish_ok = true;
};

/// geometry_msgs/PoseArray with stamp 0, frame_id "" and no poses, in XCDR1 little endian:
/// header 00 01 00 00; body: sec, nanosec, string length 1 and its NUL at 12, padding to 16,
/// pose count 0 at 16.
const Bytes kEmptyPoseArray = {0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                               1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};

BridgeParameters parameters() {
  BridgeParameters p;
  p.topics = {"/odom", "/waypoints"};
  p.topic_types = {"nav_msgs/msg/Odometry", "geometry_msgs/msg/PoseArray"};
  p.topic_qos = {"best_effort", "latched"};
  p.client_publish_topics = {"/waypoints", "/waypoint_speeds"};
  p.client_publish_types = {"geometry_msgs/msg/PoseArray", "std_msgs/msg/Float32MultiArray"};
  p.trigger_services = {"/track_controller/start"};
  p.max_message_bytes = 2048;
  return p;
}

class BridgeSession : public ::testing::Test {
 protected:
  BridgeSession() : catalog(parameters(), msgs::builtinTypes()), session(catalog, actions) {}

  /// The last reply is an error status; returns its message.
  std::string lastError() {
    EXPECT_FALSE(actions.texts.empty());
    if (actions.texts.empty()) return {};
    const json& t = actions.texts.back();
    EXPECT_EQ(t["op"], "status");
    EXPECT_EQ(t["level"], 2);
    return t.value("message", "");
  }
  void advertiseWaypoints(std::uint32_t id) {
    session.onText(
        R"({"op":"advertise","channels":[{"id":)" + std::to_string(id) +
        R"(,"topic":"/waypoints","encoding":"cdr","schemaName":"geometry_msgs/msg/PoseArray"}]})");
  }
  static Bytes messageData(std::uint32_t channel, const Bytes& payload) {
    Bytes f = {0x01, static_cast<std::uint8_t>(channel), 0, 0, 0};
    for (const std::uint8_t b : payload)
      f.push_back(b);  // (insert() trips GCC 12's -Warray-bounds)
    return f;
  }

  Catalog catalog;
  Recorder actions;
  ClientSession session;
};

TEST_F(BridgeSession, StartSendsServerInfoAdvertiseAndServices) {
  session.start("bridge", "1");
  ASSERT_EQ(actions.texts.size(), 3u);
  EXPECT_EQ(actions.texts[0]["op"], "serverInfo");
  EXPECT_EQ(actions.texts[1]["op"], "advertise");
  EXPECT_EQ(actions.texts[1]["channels"].size(), 2u);
  EXPECT_EQ(actions.texts[1]["channels"][1]["topic"], "/waypoints");
  EXPECT_EQ(actions.texts[1]["channels"][1]["id"], 2);
  EXPECT_EQ(actions.texts[2]["op"], "advertiseServices");
  EXPECT_EQ(actions.texts[2]["services"][0]["name"], "/track_controller/start");
}

TEST_F(BridgeSession, SubscribeAndUnsubscribe) {
  session.onText(R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":1}]})");
  EXPECT_TRUE(actions.texts.empty());
  EXPECT_EQ(actions.wanted, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(session.subscriptionFor(1), 7u);
  EXPECT_FALSE(session.subscriptionFor(2).has_value());
  session.onText(R"({"op":"unsubscribe","subscriptionIds":[7]})");
  EXPECT_EQ(actions.released, (std::vector<std::uint32_t>{1}));
  EXPECT_FALSE(session.subscriptionFor(1).has_value());
}

TEST_F(BridgeSession, SubscribeToUnknownChannelIsRefusedAndChangesNothing) {
  session.onText(
      R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1},{"id":2,"channelId":99}]})");
  EXPECT_NE(lastError().find("unknown channel id 99"), std::string::npos);
  EXPECT_TRUE(actions.wanted.empty()) << "all or nothing: channel 1 must not be subscribed";
  EXPECT_EQ(session.refusedMessages(), 1u);
}

TEST_F(BridgeSession, DuplicateSubscriptionIdOrChannelIsRefused) {
  session.onText(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})");
  session.onText(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":2}]})");
  EXPECT_NE(lastError().find("already in use"), std::string::npos);
  session.onText(R"({"op":"subscribe","subscriptions":[{"id":2,"channelId":1}]})");
  EXPECT_NE(lastError().find("already subscribed"), std::string::npos);
  EXPECT_EQ(actions.wanted.size(), 1u);
}

TEST_F(BridgeSession, UnsubscribeUnknownIdIsRefused) {
  session.onText(R"({"op":"unsubscribe","subscriptionIds":[3]})");
  EXPECT_NE(lastError().find("unknown subscription id 3"), std::string::npos);
  EXPECT_TRUE(actions.released.empty());
}

TEST_F(BridgeSession, MalformedJsonAndUnknownOpsGetAnErrorStatus) {
  session.onText("{this is not json");
  EXPECT_NE(lastError().find("malformed JSON"), std::string::npos);
  session.onText(R"({"op":"setParameters","parameters":[]})");
  EXPECT_NE(lastError().find("unsupported op 'setParameters'"), std::string::npos);
  EXPECT_EQ(session.refusedMessages(), 2u);
}

TEST_F(BridgeSession, OversizedMessagesAreRefusedBeforeParsing) {
  session.onText(std::string(2049, ' '));
  EXPECT_NE(lastError().find("exceeds max_message_bytes 2048"), std::string::npos);
  const Bytes big(4096, 0x01);
  session.onBinary(big.data(), big.size());
  EXPECT_NE(lastError().find("binary message of 4096 bytes"), std::string::npos);
  EXPECT_TRUE(actions.published.empty());
}

TEST_F(BridgeSession, ClientPublishReachesTheAllowedTopic) {
  advertiseWaypoints(5);
  EXPECT_TRUE(actions.texts.empty());
  const Bytes frame = messageData(5, kEmptyPoseArray);
  session.onBinary(frame.data(), frame.size());
  ASSERT_EQ(actions.published.size(), 1u);
  EXPECT_EQ(actions.published[0].first, 0u);  // client_publish_topics[0] = /waypoints
  EXPECT_EQ(actions.published[0].second, kEmptyPoseArray);
}

TEST_F(BridgeSession, ClientAdvertiseAcceptsTheTypeNameWithoutMsg) {
  session.onText(
      R"({"op":"advertise","channels":[{"id":3,"topic":"/waypoints","encoding":"cdr","schemaName":"geometry_msgs/PoseArray"}]})");
  EXPECT_TRUE(actions.texts.empty());
  const Bytes frame = messageData(3, kEmptyPoseArray);
  session.onBinary(frame.data(), frame.size());
  EXPECT_EQ(actions.published.size(), 1u);
}

TEST_F(BridgeSession, ClientAdvertiseOfForbiddenTopicWrongTypeOrEncodingIsRefused) {
  session.onText(
      R"({"op":"advertise","channels":[{"id":1,"topic":"/cmd_vel","encoding":"cdr","schemaName":"geometry_msgs/msg/Twist"}]})");
  EXPECT_NE(lastError().find("may not publish /cmd_vel"), std::string::npos);
  session.onText(
      R"({"op":"advertise","channels":[{"id":1,"topic":"/waypoints","encoding":"cdr","schemaName":"nav_msgs/msg/Path"}]})");
  EXPECT_NE(lastError().find("has type geometry_msgs/msg/PoseArray"), std::string::npos);
  session.onText(
      R"({"op":"advertise","channels":[{"id":1,"topic":"/waypoints","encoding":"json","schemaName":"geometry_msgs/msg/PoseArray"}]})");
  EXPECT_NE(lastError().find("encoding 'json'"), std::string::npos);
  // Nothing was advertised, so data on channel 1 is refused.
  const Bytes frame = messageData(1, {0, 1, 0, 0});
  session.onBinary(frame.data(), frame.size());
  EXPECT_NE(lastError().find("not advertised"), std::string::npos);
  EXPECT_TRUE(actions.published.empty());
}

TEST_F(BridgeSession, DataWithoutCdrHeaderIsRefused) {
  advertiseWaypoints(2);
  for (const Bytes& payload : {Bytes{}, Bytes{0, 1}, Bytes{7, 7, 0, 0, 1}}) {
    const Bytes frame = messageData(2, payload);
    session.onBinary(frame.data(), frame.size());
    lastError();
  }
  EXPECT_TRUE(actions.published.empty());
}

TEST_F(BridgeSession, DataThatIsNotTheAdvertisedTypeIsRefusedWithTheReason) {
  advertiseWaypoints(2);
  Bytes truncated = kEmptyPoseArray;
  truncated.resize(20);  // the pose count is cut off
  const Bytes frame = messageData(2, truncated);
  session.onBinary(frame.data(), frame.size());
  const std::string error = lastError();
  EXPECT_NE(error.find("is not a valid geometry_msgs/msg/PoseArray"), std::string::npos) << error;
  EXPECT_NE(error.find("poses"), std::string::npos) << error;
  EXPECT_TRUE(actions.published.empty());
}

TEST_F(BridgeSession, UnadvertisedChannelNoLongerPublishes) {
  advertiseWaypoints(2);
  session.onText(R"({"op":"unadvertise","channelIds":[2]})");
  const Bytes frame = messageData(2, {0, 1, 0, 0});
  session.onBinary(frame.data(), frame.size());
  EXPECT_NE(lastError().find("not advertised"), std::string::npos);
  session.onText(R"({"op":"unadvertise","channelIds":[2]})");
  EXPECT_NE(lastError().find("unknown client channel id 2"), std::string::npos);
}

TEST_F(BridgeSession, ReadvertisingAnActiveClientChannelIsRefused) {
  advertiseWaypoints(2);
  advertiseWaypoints(2);
  EXPECT_NE(lastError().find("already advertised"), std::string::npos);
}

TEST_F(BridgeSession, FailedDdsPublishGivesAWarning) {
  actions.publish_ok = false;
  advertiseWaypoints(2);
  const Bytes frame = messageData(2, kEmptyPoseArray);
  session.onBinary(frame.data(), frame.size());
  ASSERT_FALSE(actions.texts.empty());
  EXPECT_EQ(actions.texts.back()["level"], 1);
}

TEST_F(BridgeSession, ServiceCallsGoToTheServerOrFailWithTheirIds) {
  const Bytes good = {0x02, 1, 0, 0, 0, 9, 0, 0, 0, 3, 0, 0, 0, 'c', 'd', 'r', 0, 1, 0, 0, 0};
  session.onBinary(good.data(), good.size());
  ASSERT_EQ(actions.calls.size(), 1u);
  EXPECT_EQ(actions.calls[0], std::make_pair(1u, 9u));

  const Bytes unknown = {0x02, 4, 0, 0, 0, 10, 0, 0, 0, 3, 0, 0, 0, 'c', 'd', 'r'};
  session.onBinary(unknown.data(), unknown.size());
  const json& f = actions.texts.back();
  EXPECT_EQ(f["op"], "serviceCallFailure");
  EXPECT_EQ(f["serviceId"], 4);
  EXPECT_EQ(f["callId"], 10);

  const Bytes json_encoded = {0x02, 1, 0, 0, 0, 11, 0, 0, 0, 4, 0, 0, 0, 'j', 's', 'o', 'n'};
  session.onBinary(json_encoded.data(), json_encoded.size());
  EXPECT_EQ(actions.texts.back()["op"], "serviceCallFailure");
  EXPECT_EQ(actions.texts.back()["callId"], 11);
  EXPECT_EQ(actions.calls.size(), 1u);
}

TEST_F(BridgeSession, RandomInputNeverThrowsAndGetsAtMostOneReply) {
  // Deterministic noise: random bytes, random JSON-ish text and mutated valid messages.
  std::mt19937 rng(20261212);
  const std::vector<std::string> valid = {
      R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})",
      R"({"op":"unsubscribe","subscriptionIds":[1]})",
      R"({"op":"advertise","channels":[{"id":2,"topic":"/waypoints","encoding":"cdr","schemaName":"geometry_msgs/msg/PoseArray"}]})",
      R"({"op":"unadvertise","channelIds":[2]})"};
  for (int i = 0; i < 5000; ++i) {
    const std::size_t before = actions.texts.size() + actions.binaries.size();
    if (i % 3 == 0) {
      Bytes b(rng() % 40);
      for (auto& x : b) x = static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() % 3 : rng());
      EXPECT_NO_THROW(session.onBinary(b.data(), b.size()));
    } else {
      std::string t = valid[rng() % valid.size()];
      for (int k = 0, edits = static_cast<int>(rng() % 4); k < edits; ++k) {
        t[rng() % t.size()] = static_cast<char>(rng() % 128);
      }
      EXPECT_NO_THROW(session.onText(t));
    }
    EXPECT_LE(actions.texts.size() + actions.binaries.size(), before + 1);
  }
  // Whatever happened, every subscription was balanced by the session's own bookkeeping.
  session.close();
  EXPECT_EQ(actions.wanted.size(), actions.released.size());
}

TEST_F(BridgeSession, CloseReleasesEverySubscription) {
  session.onText(
      R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1},{"id":2,"channelId":2}]})");
  session.close();
  EXPECT_EQ(actions.released.size(), 2u);
  EXPECT_FALSE(session.subscriptionFor(1).has_value());
}

}  // namespace
}  // namespace orchard_nav::bridge
