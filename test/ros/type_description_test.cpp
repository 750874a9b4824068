// `~/get_type_description` as a Jazzy tool (`ros2 interface`-style type lookup, Foxglove,
// rosbag2) calls it: a client written directly on Fast DDS (ros2_param_client.hpp) asks a node
// of ours for the types it uses. The description served is checked against the published Jazzy
// hashes by hashing it here, with a REP 2011 serialiser of the test's own, not ours.
#include <gtest/gtest.h>
#include <openssl/evp.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "domain_lease.hpp"
#include "orchard_nav/msgs/type_registry.hpp"
#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/type_description_messages.hpp"
#include "ros2_param_client.hpp"

namespace orchard_nav::ros {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
namespace tdi = type_description_interfaces;
using Client = test::RawServiceClient<
    tdi::srv::GetTypeDescription_Request, tdi::srv::GetTypeDescription_RequestPubSubType,
    tdi::srv::GetTypeDescription_Response, tdi::srv::GetTypeDescription_ResponsePubSubType>;

constexpr const char* kTwistHash =
    "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a";
constexpr const char* kGetTypeDescriptionHash =
    "RIHS01_69b9c19c1021405984cc60dbbb1edceb147a6538b411d812ba6afabeed962cd5";
constexpr const char* kParameterEventHash =
    "RIHS01_043e627780fcad87a22d225bc2a037361dba713fca6a6b9f4b869a5aa0393204";

// REP 2011: json.dumps of {type_description, referenced_type_descriptions} without default
// values, separators (', ', ': '), then sha256.
std::string individualJson(const tdi::msg::IndividualTypeDescription& d) {
  std::ostringstream out;
  out << "{\"type_name\": \"" << d.type_name() << "\", \"fields\": [";
  for (std::size_t i = 0; i < d.fields().size(); ++i) {
    const auto& f = d.fields()[i];
    out << (i ? ", " : "") << "{\"name\": \"" << f.name()
        << "\", \"type\": {\"type_id\": " << static_cast<int>(f.type().type_id())
        << ", \"capacity\": " << f.type().capacity()
        << ", \"string_capacity\": " << f.type().string_capacity() << ", \"nested_type_name\": \""
        << f.type().nested_type_name() << "\"}}";
  }
  out << "]}";
  return out.str();
}

std::string rihs01(const tdi::msg::TypeDescription& d) {
  std::string json = "{\"type_description\": " + individualJson(d.type_description()) +
                     ", \"referenced_type_descriptions\": [";
  for (std::size_t i = 0; i < d.referenced_type_descriptions().size(); ++i) {
    json += (i ? ", " : "") + individualJson(d.referenced_type_descriptions()[i]);
  }
  json += "]}";
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(json.data(), json.size(), digest, &length, EVP_sha256(), nullptr);
  std::string hex = "RIHS01_";
  char byte[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(byte, sizeof(byte), "%02x", digest[i]);
    hex += byte;
  }
  return hex;
}

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class TypeDescriptionTest : public ::testing::Test {
 protected:
  TypeDescriptionTest() {
    node_.finishParameters();
    twist_ = node_.createPublisher<geometry_msgs::msg::Twist>("/cmd_vel", Qos::defaults());
    poses_ = node_.createSubscription<geometry_msgs::msg::PoseArray>("/waypoints", Qos::defaults(),
                                                                     [](const auto&) {});
    trigger_ = node_.createService<TriggerService>("~/start", [](const auto&, auto&) {});
    spinner_ = std::thread([this] { context_.executor().spin(); });
  }
  ~TypeDescriptionTest() override {
    context_.executor().shutdown();
    spinner_.join();
  }

  std::optional<tdi::srv::GetTypeDescription_Response> call(const std::string& name,
                                                            const std::string& hash, bool sources) {
    tdi::srv::GetTypeDescription_Request request;
    request.type_name(name);
    request.type_hash(hash);
    request.include_type_sources(sources);
    return client_.call(request, milliseconds(5000));
  }

  test::DomainLease lease_;
  Context context_{ContextOptions{lease_.id(), false, 1u << 20}};
  Node node_{context_, NodeOptions{"type_probe", "/", {}}};
  std::shared_ptr<Publisher<geometry_msgs::msg::Twist>> twist_;
  std::shared_ptr<Subscription<geometry_msgs::msg::PoseArray>> poses_;
  std::shared_ptr<ServiceServer<TriggerService>> trigger_;
  std::thread spinner_;
  test::RawParticipant participant_{lease_.id()};
  Client client_{participant_, "/type_probe/get_type_description"};

  void waitForService() {
    const auto deadline = std::chrono::steady_clock::now() + seconds(20);
    while (!client_.available() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(milliseconds(20));
    }
    ASSERT_TRUE(client_.available()) << "/type_probe/get_type_description";
  }
};

TEST_F(TypeDescriptionTest, ServesAPublishedTypeWhoseDescriptionHashesToJazzysHash) {
  waitForService();
  const auto reply = call("geometry_msgs/msg/Twist", kTwistHash, true);
  ASSERT_TRUE(reply.has_value());
  ASSERT_TRUE(reply->successful()) << reply->failure_reason();
  EXPECT_EQ(reply->failure_reason(), "");
  const auto& d = reply->type_description();
  EXPECT_EQ(d.type_description().type_name(), "geometry_msgs/msg/Twist");
  ASSERT_EQ(d.referenced_type_descriptions().size(), 1u);
  EXPECT_EQ(d.referenced_type_descriptions()[0].type_name(), "geometry_msgs/msg/Vector3");
  EXPECT_EQ(rihs01(d), kTwistHash);

  // Sources: Twist then Vector3, each its .msg text without the last newline.
  ASSERT_EQ(reply->type_sources().size(), 2u);
  EXPECT_EQ(reply->type_sources()[0].type_name(), "geometry_msgs/msg/Twist");
  EXPECT_EQ(reply->type_sources()[0].encoding(), "msg");
  std::string twist_text = fileText(std::string(IDL_DIR) + "/geometry_msgs/msg/Twist.msg");
  ASSERT_FALSE(twist_text.empty());
  if (twist_text.back() == '\n') twist_text.pop_back();
  EXPECT_EQ(reply->type_sources()[0].raw_file_contents(), twist_text);
  EXPECT_EQ(reply->type_sources()[1].type_name(), "geometry_msgs/msg/Vector3");

  // Without sources, as rcl: the description only.
  const auto bare = call("geometry_msgs/msg/Twist", kTwistHash, false);
  ASSERT_TRUE(bare.has_value());
  EXPECT_TRUE(bare->successful());
  EXPECT_TRUE(bare->type_sources().empty());
  EXPECT_EQ(rihs01(bare->type_description()), kTwistHash);
}

TEST_F(TypeDescriptionTest, ServesSubscribedServedAndTheLayersOwnTypes) {
  waitForService();
  // The service itself, and /parameter_events, with their published Jazzy hashes.
  for (const auto& [name, hash] :
       {std::pair<std::string, std::string>{"type_description_interfaces/srv/GetTypeDescription",
                                            kGetTypeDescriptionHash},
        {"rcl_interfaces/msg/ParameterEvent", kParameterEventHash}}) {
    const auto reply = call(name, hash, false);
    ASSERT_TRUE(reply.has_value()) << name;
    ASSERT_TRUE(reply->successful()) << name << ": " << reply->failure_reason();
    EXPECT_EQ(reply->type_description().type_description().type_name(), name);
    EXPECT_EQ(rihs01(reply->type_description()), hash) << name;
  }

  // A subscription's type, with the defaults rosidl prints (Quaternion w = 1.0).
  const std::string pose_array_hash = msgs::builtinTypes().typeHash("geometry_msgs/msg/PoseArray");
  const auto poses = call("geometry_msgs/msg/PoseArray", pose_array_hash, false);
  ASSERT_TRUE(poses.has_value());
  ASSERT_TRUE(poses->successful()) << poses->failure_reason();
  EXPECT_EQ(rihs01(poses->type_description()), pose_array_hash);
  bool saw_w = false;
  for (const auto& referenced : poses->type_description().referenced_type_descriptions()) {
    if (referenced.type_name() != "geometry_msgs/msg/Quaternion") continue;
    ASSERT_EQ(referenced.fields().size(), 4u);
    EXPECT_EQ(referenced.fields()[3].name(), "w");
    EXPECT_EQ(referenced.fields()[3].default_value(), "1.0");
    saw_w = true;
  }
  EXPECT_TRUE(saw_w);

  // A service's type: its sources are the .srv and implicit members.
  const auto trigger =
      call("std_srvs/srv/Trigger", msgs::builtinTypes().typeHash("std_srvs/srv/Trigger"), true);
  ASSERT_TRUE(trigger.has_value());
  ASSERT_TRUE(trigger->successful()) << trigger->failure_reason();
  ASSERT_FALSE(trigger->type_sources().empty());
  EXPECT_EQ(trigger->type_sources()[0].encoding(), "srv");
  bool saw_implicit = false;
  for (const auto& s : trigger->type_sources()) {
    if (s.type_name() == "std_srvs/srv/Trigger_Request") {
      EXPECT_EQ(s.encoding(), "implicit");
      EXPECT_EQ(s.raw_file_contents(), "");
      saw_implicit = true;
    }
  }
  EXPECT_TRUE(saw_implicit);
}

TEST_F(TypeDescriptionTest, AnswersUnusedAndMalformedHashesAsRclDoes) {
  waitForService();
  // A well-formed hash of a type the node does not use (nav_msgs/msg/Odometry).
  const auto unused =
      call("nav_msgs/msg/Odometry", msgs::builtinTypes().typeHash("nav_msgs/msg/Odometry"), true);
  ASSERT_TRUE(unused.has_value());
  EXPECT_FALSE(unused->successful());
  EXPECT_EQ(unused->failure_reason(), "Type not currently in use by this node");

  // The right name with a wrong hash: rcl looks up by hash only.
  std::string wrong = kTwistHash;
  wrong.back() = wrong.back() == '0' ? '1' : '0';
  const auto mismatch = call("geometry_msgs/msg/Twist", wrong, true);
  ASSERT_TRUE(mismatch.has_value());
  EXPECT_FALSE(mismatch->successful());
  EXPECT_EQ(mismatch->failure_reason(), "Type not currently in use by this node");

  const std::vector<std::string> malformed = {"", "RIHS01_abc", "RIHS02_" + std::string(64, '0'),
                                              "RIHS01_" + std::string(63, '0') + "g"};
  for (const std::string& bad : malformed) {
    const auto reply = call("geometry_msgs/msg/Twist", bad, true);
    ASSERT_TRUE(reply.has_value()) << bad;
    EXPECT_FALSE(reply->successful()) << bad;
    EXPECT_EQ(reply->failure_reason(), "Failed to parse type hash") << bad;
  }

  // Upper-case hex digits name the same bytes.
  std::string upper = kTwistHash;
  for (std::size_t i = 7; i < upper.size(); ++i)
    upper[i] = static_cast<char>(std::toupper(upper[i]));
  const auto reply = call("geometry_msgs/msg/Twist", upper, false);
  ASSERT_TRUE(reply.has_value());
  EXPECT_TRUE(reply->successful()) << reply->failure_reason();
}

// rclcpp's read-only start_type_description_service: false at start-up leaves the service out.
// The node with the service, made after it on the same participant, is the control: once its
// service is discovered, the other node's would be too.
TEST(TypeDescriptionParameter, FalseAtStartUpLeavesTheServiceOut) {
  test::DomainLease lease;
  Context context{ContextOptions{lease.id(), false, 1u << 20}};
  RosArgs args;
  args.params.push_back({"", "start_type_description_service", "false"});
  Node without(context, NodeOptions{"without_types", "/", args});
  without.finishParameters();
  Node with(context, NodeOptions{"with_types", "/", {}});
  with.finishParameters();
  std::thread spinner([&] { context.executor().spin(); });
  test::RawParticipant participant{lease.id()};
  Client control{participant, "/with_types/get_type_description"};
  Client absent{participant, "/without_types/get_type_description"};
  const auto deadline = std::chrono::steady_clock::now() + seconds(20);
  while (!control.available() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(20));
  }
  EXPECT_TRUE(control.available()) << "the control node's service";
  std::this_thread::sleep_for(milliseconds(1000));
  EXPECT_FALSE(absent.available()) << "start_type_description_service:=false";
  context.executor().shutdown();
  spinner.join();
}

}  // namespace
}  // namespace orchard_nav::ros
