// AnyDurabilitySubscription on two participants of this process (UDP loopback): a volatile
// publisher and a transient-local publisher that latched its sample before the subscription
// existed both reach it, each sample once; samples wait in the readers' KEEP_LAST history, not in
// an unbounded queue, while the subscriber's executor is not spinning.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <vector>

#include "domain_lease.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::ros {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

class AnyDurability : public ::testing::Test {
 protected:
  void SetUp() override {
    publisher_context_ = std::make_unique<Context>(ContextOptions{lease_.id(), false, 1u << 20});
    subscriber_context_ = std::make_unique<Context>(ContextOptions{lease_.id(), false, 1u << 20});
    publisher_node_ =
        std::make_unique<Node>(*publisher_context_, NodeOptions{"any_durability_pub", "/", {}});
    publisher_node_->finishParameters();
    subscriber_node_ =
        std::make_unique<Node>(*subscriber_context_, NodeOptions{"any_durability_sub", "/", {}});
    subscriber_node_->finishParameters();
  }

  void subscribe() {
    subscription_ = subscriber_node_->createAnyDurabilitySubscription<std_msgs::msg::String>(
        "/any_durability", kMissionTopicDepth,
        [this](const std::shared_ptr<const std_msgs::msg::String>& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          received_.push_back(m->data());
        });
  }
  std::vector<std::string> received() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }
  bool spinUntil(const std::function<bool()>& done, milliseconds timeout) {
    return subscriber_context_->executor().spinUntil(done, timeout);
  }
  static std_msgs::msg::String text(const std::string& s) {
    std_msgs::msg::String m;
    m.data(s);
    return m;
  }

  test::DomainLease lease_;
  std::unique_ptr<Context> publisher_context_, subscriber_context_;
  std::unique_ptr<Node> publisher_node_, subscriber_node_;
  std::shared_ptr<AnyDurabilitySubscription<std_msgs::msg::String>> subscription_;
  std::mutex mutex_;
  std::vector<std::string> received_;
};

TEST_F(AnyDurability, TheLatchedSampleOfAnEarlierPublisherArrivesOnce) {
  auto latched =
      publisher_node_->createPublisher<std_msgs::msg::String>("/any_durability", Qos::latched());
  ASSERT_TRUE(latched->publish(text("latched before")));
  subscribe();
  ASSERT_TRUE(spinUntil([&] { return !received().empty(); }, seconds(10)))
      << "the latched sample did not arrive";
  // Both readers match the transient-local writer; the sample written after the match reaches
  // both of them and must still be delivered once.
  ASSERT_TRUE(spinUntil(
      [&] {
        return subscription_->matchedPublishers() == 1 &&
               subscription_->matchedLatchedPublishers() == 1;
      },
      seconds(10)));
  ASSERT_TRUE(latched->publish(text("after match")));
  ASSERT_TRUE(spinUntil([&] { return received().size() >= 2; }, seconds(10)));
  spinUntil([] { return false; }, milliseconds(500));  // a duplicate would arrive by now
  EXPECT_EQ(received(), (std::vector<std::string>{"latched before", "after match"}));
}

TEST_F(AnyDurability, AVolatilePublisherIsHeard) {
  subscribe();
  auto plain =
      publisher_node_->createPublisher<std_msgs::msg::String>("/any_durability", Qos::defaults());
  // Matching is discovered on each side on its own: a volatile writer drops what it writes
  // before it has matched the reader, so both sides are waited for.
  ASSERT_TRUE(spinUntil(
      [&] { return subscription_->matchedPublishers() == 1 && plain->matchedSubscriptions() == 1; },
      seconds(10)));
  EXPECT_EQ(subscription_->matchedLatchedPublishers(), 0);  // DDS: TL reader ≠ volatile writer
  for (const char* s : {"one", "two", "three"}) ASSERT_TRUE(plain->publish(text(s)));
  ASSERT_TRUE(spinUntil([&] { return received().size() >= 3; }, seconds(10)));
  spinUntil([] { return false; }, milliseconds(300));
  EXPECT_EQ(received(), (std::vector<std::string>{"one", "two", "three"}));
}

// Samples are taken on the spinning thread: while the subscriber does not spin (a stalled
// callback), a burst deeper than the readers waits in their KEEP_LAST histories, which keep the
// newest kMissionTopicDepth; when it spins again, those arrive, oldest first. (A listener that
// took every sample into a queue would deliver all of them.)
TEST_F(AnyDurability, AStalledSubscriberGetsTheNewestDepthSamples) {
  subscribe();
  auto latched =
      publisher_node_->createPublisher<std_msgs::msg::String>("/any_durability", Qos::latched(30));
  ASSERT_TRUE(spinUntil(
      [&] {
        return subscription_->matchedPublishers() == 1 &&
               subscription_->matchedLatchedPublishers() == 1;
      },
      seconds(10)));
  constexpr int kBurst = kMissionTopicDepth + 5;
  for (int i = 1; i <= kBurst; ++i) ASSERT_TRUE(latched->publish(text(std::to_string(i))));
  // Reliable: acknowledged once both readers hold (or have overwritten) every sample. Nothing
  // is taken meanwhile: the subscriber's executor is not spinning.
  ASSERT_TRUE(latched->waitForAcknowledgments(milliseconds(10000)));
  ASSERT_TRUE(received().empty());
  ASSERT_TRUE(spinUntil([&] { return received().size() >= kMissionTopicDepth; }, seconds(10)));
  spinUntil([] { return false; }, milliseconds(500));  // a duplicate or an older one by now
  std::vector<std::string> newest;
  for (int i = kBurst - kMissionTopicDepth + 1; i <= kBurst; ++i) {
    newest.push_back(std::to_string(i));
  }
  EXPECT_EQ(received(), newest);
}

TEST_F(AnyDurability, BothKindsOfPublisherAtOnce) {
  auto latched =
      publisher_node_->createPublisher<std_msgs::msg::String>("/any_durability", Qos::latched());
  auto plain =
      publisher_node_->createPublisher<std_msgs::msg::String>("/any_durability", Qos::defaults());
  ASSERT_TRUE(latched->publish(text("latched")));
  subscribe();
  ASSERT_TRUE(spinUntil(
      [&] {
        return subscription_->matchedPublishers() == 2 && plain->matchedSubscriptions() == 1 &&
               !received().empty();
      },
      seconds(10)));
  ASSERT_TRUE(plain->publish(text("volatile")));
  ASSERT_TRUE(latched->publish(text("latched again")));
  ASSERT_TRUE(spinUntil([&] { return received().size() >= 3; }, seconds(10)));
  spinUntil([] { return false; }, milliseconds(500));
  auto got = received();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got.front(), "latched");
  std::sort(got.begin() + 1, got.end());  // two writers: no order between them
  EXPECT_EQ(got[1], "latched again");
  EXPECT_EQ(got[2], "volatile");
}

}  // namespace
}  // namespace orchard_nav::ros
