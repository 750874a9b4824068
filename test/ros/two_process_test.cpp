// Two processes over UDP loopback: every message type goes to the echo peer and back, and
// comes back equal field for field (the generated operator== compares every member).
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "child_process.hpp"
#include "orchard_nav/ros/node.hpp"
#include "sample_messages.hpp"

namespace orchard_nav {
namespace {

class TwoProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = test::testDomainId(1);
    peer_ = std::make_unique<test::ChildProcess>(
        std::vector<std::string>{ECHO_PEER_PATH},
        std::vector<std::string>{"ROS_DOMAIN_ID=" + std::to_string(domain_)});
    context_ = std::make_unique<ros::Context>(ros::ContextOptions{domain_, false, 8u << 20});
    node_ = std::make_unique<ros::Node>(*context_, ros::NodeOptions{"tester", "/", {}});
    node_->finishParameters();
  }
  void TearDown() override {
    node_.reset();
    context_.reset();
    EXPECT_EQ(peer_->stop(), 0) << "the echo peer should exit cleanly on SIGTERM";
  }

  int domain_ = 0;
  std::unique_ptr<test::ChildProcess> peer_;
  std::unique_ptr<ros::Context> context_;
  std::unique_ptr<ros::Node> node_;
};

TEST_F(TwoProcessTest, EveryMessageTypeCrossesBothWaysUnchanged) {
  std::map<std::string, bool> ok;
  std::vector<std::shared_ptr<void>> keep;
  std::vector<std::function<bool()>> matched;
  std::vector<std::function<void()>> send;
  test::forEachSampleType(
      [&](const std::string& name, const auto& sample) {
        using M = std::decay_t<decltype(sample)>;
        ok[name] = false;
        auto pub = node_->createPublisher<M>("/echo/in/" + name, ros::Qos::defaults());
        auto sub = node_->createSubscription<M>(
            "/echo/out/" + name, ros::Qos::defaults(),
            [&ok, name, sample](const std::shared_ptr<const M>& msg) {
              EXPECT_TRUE(*msg == sample) << name << " changed on the way";
              ok[name] = *msg == sample;
            });
        matched.push_back(
            [pub, sub] { return pub->matchedSubscriptions() > 0 && sub->matchedPublishers() > 0; });
        send.push_back([pub, sample] { pub->publish(sample); });
        keep.push_back(pub);
        keep.push_back(sub);
      },
      3);
  const bool all_matched = context_->executor().spinUntil(
      [&] {
        for (auto& m : matched) {
          if (!m()) return false;
        }
        return true;
      },
      std::chrono::seconds(20));
  ASSERT_TRUE(all_matched) << "the echo peer's endpoints did not all match";
  // Matching is seen at different moments on the two sides (the peer's writer may not know our
  // reader yet), so resend what has not come back every 0.5 s.
  const auto resend = [&] {
    std::size_t i = 0;
    test::forEachSampleType(
        [&](const std::string& name, const auto&) {
          if (!ok[name]) send[i]();
          ++i;
        },
        3);
  };
  resend();
  auto timer = node_->createTimer(std::chrono::milliseconds(500), resend);
  context_->executor().spinUntil(
      [&] {
        for (auto& [name, done] : ok) {
          if (!done) return false;
        }
        return true;
      },
      std::chrono::seconds(20));
  for (const auto& [name, done] : ok) EXPECT_TRUE(done) << name << " did not come back equal";
}

TEST_F(TwoProcessTest, ConcurrentTriggerCallersEachGetTheirOwnAnswer) {
  constexpr int kClients = 4;
  constexpr int kCallsEach = 3;
  std::vector<std::shared_ptr<ros::ServiceClient<ros::TriggerService>>> clients;
  std::vector<std::unique_ptr<ros::Node>> nodes;
  for (int i = 0; i < kClients; ++i) {
    nodes.push_back(std::make_unique<ros::Node>(
        *context_, ros::NodeOptions{"caller_" + std::to_string(i), "/", {}}));
    nodes.back()->finishParameters();
    clients.push_back(nodes.back()->createClient<ros::TriggerService>("/echo/trigger"));
  }
  const bool ready = context_->executor().spinUntil(
      [&] {
        for (auto& c : clients) {
          if (!c->serviceReady()) return false;
        }
        return true;
      },
      std::chrono::seconds(20));
  ASSERT_TRUE(ready) << "the echo peer's Trigger service did not match every client";

  // All requests go out before any reply is read: the server sees them interleaved.
  std::vector<std::vector<std::string>> answers(kClients);
  for (int round = 0; round < kCallsEach; ++round) {
    for (int i = 0; i < kClients; ++i) {
      ASSERT_TRUE(clients[i]->asyncCall(std_srvs::srv::Trigger_Request(),
                                        [&answers, i](const std_srvs::srv::Trigger_Response& r) {
                                          EXPECT_TRUE(r.success());
                                          answers[i].push_back(r.message());
                                        }));
    }
  }
  context_->executor().spinUntil(
      [&] {
        for (auto& a : answers) {
          if (a.size() < kCallsEach) return false;
        }
        return true;
      },
      std::chrono::seconds(20));
  // Each caller got exactly its own replies, and together they are the server's calls 1..N
  // once each: no reply was delivered to two callers or lost.
  std::set<std::string> all;
  for (int i = 0; i < kClients; ++i) {
    EXPECT_EQ(answers[i].size(), static_cast<std::size_t>(kCallsEach)) << "client " << i;
    all.insert(answers[i].begin(), answers[i].end());
  }
  EXPECT_EQ(all.size(), static_cast<std::size_t>(kClients * kCallsEach));
  for (int n = 1; n <= kClients * kCallsEach; ++n) {
    EXPECT_EQ(all.count("call " + std::to_string(n)), 1u) << "call " << n;
  }
  // The synchronous form on top of the same path.
  const auto reply = clients[0]->call(std_srvs::srv::Trigger_Request(), std::chrono::seconds(10));
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->message(), "call " + std::to_string(kClients * kCallsEach + 1));
}

}  // namespace
}  // namespace orchard_nav
