// ServiceClient bookkeeping without a server: a call() that times out forgets its request, and
// an asyncCall() whose reply does not come within the reply expiry is dropped, so neither piles
// up entries (nor callbacks holding captures) in a client that calls a dead service forever.
#include <gtest/gtest.h>

#include "child_process.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::ros {
namespace {

using namespace std::chrono_literals;

class ServiceClientTest : public ::testing::Test {
 protected:
  ServiceClientTest()
      : context_(ContextOptions{test::testDomainId(1), false, 1u << 20}),
        node_(context_, NodeOptions{"caller", "/", {}}) {
    node_.finishParameters();
    client_ = node_.createClient<TriggerService>("/nobody/trigger");
  }

  Context context_;
  Node node_;
  std::shared_ptr<ServiceClient<TriggerService>> client_;
};

TEST_F(ServiceClientTest, TimedOutCallLeavesNothingBehind) {
  EXPECT_FALSE(client_->serviceReady());
  const auto before = std::chrono::steady_clock::now();
  EXPECT_FALSE(client_->call(std_srvs::srv::Trigger_Request(), 100ms).has_value());
  EXPECT_GE(std::chrono::steady_clock::now() - before, 100ms);
  EXPECT_EQ(client_->pendingRequests(), 0u);
  for (int i = 0; i < 5; ++i) client_->call(std_srvs::srv::Trigger_Request(), 10ms);
  EXPECT_EQ(client_->pendingRequests(), 0u);
}

TEST_F(ServiceClientTest, UnansweredAsyncCallsExpire) {
  client_->setReplyExpiry(100ms);
  int answered = 0;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(client_->asyncCall(std_srvs::srv::Trigger_Request(),
                                   [&](const std_srvs::srv::Trigger_Response&) { ++answered; }));
  }
  EXPECT_EQ(client_->pendingRequests(), 3u);
  context_.executor().spinUntil([] { return false; }, 150ms);
  // Expired entries go when the client next sends (or receives a reply).
  ASSERT_TRUE(client_->asyncCall(std_srvs::srv::Trigger_Request(),
                                 [&](const std_srvs::srv::Trigger_Response&) { ++answered; }));
  EXPECT_EQ(client_->pendingRequests(), 1u);
  EXPECT_EQ(answered, 0);
}

}  // namespace
}  // namespace orchard_nav::ros
