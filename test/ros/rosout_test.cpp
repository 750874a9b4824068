// /rosout: every record of a node's logger as rcl_interfaces/msg/Log, kept for a late reader
// (transient local), filtered by --log-level, absent with --disable-rosout-logs.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <vector>

#include "domain_lease.hpp"
#include "orchard_nav/ros/log_message.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::ros {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

class Rosout : public ::testing::Test {
 protected:
  std::unique_ptr<Node> talker(const std::vector<std::string>& args) {
    auto node = std::make_unique<Node>(talker_context_,
                                       NodeOptions{"rosout_talker", "/robot", parseRosArgs(args)});
    node->finishParameters();
    return node;
  }
  /// Subscribes /rosout from the other participant (a late joiner: after the records).
  void listen() {
    // Without a /rosout writer of its own, so that every matched writer is the talker's.
    listener_ = std::make_unique<Node>(
        listener_context_,
        NodeOptions{"rosout_listener", "/", parseRosArgs({"--ros-args", "--disable-rosout-logs"})});
    listener_->finishParameters();
    subscription_ = listener_->createSubscription<rcl_interfaces::msg::Log>(
        "/rosout", Qos::rosout(), [this](const std::shared_ptr<const rcl_interfaces::msg::Log>& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (m->name() == "robot.rosout_talker") records_.push_back(*m);
        });
  }
  std::vector<rcl_interfaces::msg::Log> records() {
    std::lock_guard<std::mutex> lock(mutex_);
    return records_;
  }
  bool spinUntil(const std::function<bool()>& done, milliseconds timeout) {
    return listener_context_.executor().spinUntil(done, timeout);
  }

  test::DomainLease lease_;
  Context talker_context_{ContextOptions{lease_.id(), false, 1u << 20}};
  Context listener_context_{ContextOptions{lease_.id(), false, 1u << 20}};
  std::unique_ptr<Node> listener_;
  std::shared_ptr<Subscription<rcl_interfaces::msg::Log>> subscription_;
  std::mutex mutex_;
  std::vector<rcl_interfaces::msg::Log> records_;
};

TEST_F(Rosout, ALateReaderGetsTheEarlierRecordsWithRclsFields) {
  auto node = talker({});
  const auto before = std::chrono::system_clock::now();
  node->logger().debug("not at the default level");
  node->logger().info("first");
  const int warn_line = __LINE__ + 1;
  node->logger().warn("second");
  node->logger().error(std::string("third"));
  // Let the publishing thread write them before anyone listens.
  std::this_thread::sleep_for(milliseconds(200));
  listen();
  ASSERT_TRUE(spinUntil([&] { return records().size() >= 3; }, seconds(10)))
      << records().size() << " records";
  spinUntil([] { return false; }, milliseconds(300));
  const auto got = records();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].msg(), "first");
  EXPECT_EQ(got[0].level(), 20);
  EXPECT_EQ(got[1].msg(), "second");
  EXPECT_EQ(got[1].level(), 30);
  EXPECT_EQ(got[2].msg(), "third");
  EXPECT_EQ(got[2].level(), 40);
  EXPECT_NE(got[1].file().find("rosout_test.cpp"), std::string::npos) << got[1].file();
  EXPECT_EQ(got[1].line(), static_cast<std::uint32_t>(warn_line));
  EXPECT_NE(got[1].function().find("TestBody"), std::string::npos) << got[1].function();
  const std::int64_t stamp_ns =
      static_cast<std::int64_t>(got[0].stamp().sec()) * 1000000000 + got[0].stamp().nanosec();
  const std::int64_t before_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(before.time_since_epoch()).count();
  EXPECT_GE(stamp_ns, before_ns);
  EXPECT_LT(stamp_ns - before_ns, 5'000'000'000);
}

TEST_F(Rosout, LogLevelArgumentsFilterAsInRcl) {
  auto node =
      talker({"--ros-args", "--log-level", "error", "--log-level", "robot.rosout_talker:=debug"});
  EXPECT_EQ(node->logger().threshold(), LogLevel::kDebug);  // the per-logger rule wins
  node->logger().debug("a debug line");
  auto quiet = std::make_unique<Node>(
      talker_context_,
      NodeOptions{"other", "/robot", parseRosArgs({"--ros-args", "--log-level", "error"})});
  EXPECT_EQ(quiet->logger().threshold(), LogLevel::kError);
  listen();
  ASSERT_TRUE(spinUntil([&] { return !records().empty(); }, seconds(10)));
  EXPECT_EQ(records().front().msg(), "a debug line");
  EXPECT_EQ(records().front().level(), 10);
}

TEST_F(Rosout, DisableRosoutLogsMeansNoWriter) {
  auto node = talker({"--ros-args", "--disable-rosout-logs"});
  node->logger().warn("only on the console");
  listen();
  // The listener matches the ros_discovery_info of the talker within this time; a /rosout
  // writer would have matched too.
  spinUntil([] { return false; }, milliseconds(1500));
  EXPECT_EQ(subscription_->matchedPublishers(), 0);
  EXPECT_TRUE(records().empty());
}

}  // namespace
}  // namespace orchard_nav::ros
