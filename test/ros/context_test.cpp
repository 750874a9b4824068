// The Context's destructor checks what Fast DDS returns: a DataReader left behind (an entity
// that outlived its owner) makes deleting the subscriber fail; the destructor names it on stderr
// and still deletes everything, so the process neither leaks the participant nor crashes.
#include <gtest/gtest.h>

#include <fastdds/dds/subscriber/DataReader.hpp>

#include <atomic>
#include <thread>

#include "child_process.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::ros {
namespace {

TEST(ContextShutdown, AReaderLeftBehindIsReportedAndDeleted) {
  namespace dds = eprosima::fastdds::dds;
  auto context = std::make_unique<Context>(ContextOptions{test::testDomainId(1), false, 1u << 20});
  dds::Topic& topic = context->topic(
      "rt/left_behind", dds::TypeSupport(new MessageTraits<std_msgs::msg::String>::PubSubType()));
  ASSERT_NE(context->subscriber().create_datareader(&topic, dds::DATAREADER_QOS_DEFAULT), nullptr);
  ::testing::internal::CaptureStderr();
  context.reset();
  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("refused to delete the subscriber"), std::string::npos) << log;
  EXPECT_EQ(log.find("refused to delete the participant"), std::string::npos) << log;
}

TEST(ContextShutdown, ACleanShutdownReportsNothing) {
  auto context = std::make_unique<Context>(ContextOptions{test::testDomainId(2), false, 1u << 20});
  {
    Node node(*context, NodeOptions{"clean", "/", {}});
    node.finishParameters();
    auto sub = node.createSubscription<std_msgs::msg::String>(
        "/chatter", Qos::defaults(), [](const std::shared_ptr<const std_msgs::msg::String>&) {});
    auto pub = node.createPublisher<std_msgs::msg::String>("/chatter", Qos::defaults());
  }
  ::testing::internal::CaptureStderr();
  context.reset();
  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(log.find("refused"), std::string::npos) << log;
}

// orchard_nav_container --isolated: what a node creates under an ExecutorScope is served by
// that executor, spun on a thread of its own, while the context's executor never spins.
TEST(ExecutorScope, ANodeCreatedUnderAScopeIsServedByThatExecutor) {
  Context context(ContextOptions{test::testDomainId(20), false, 1u << 20});
  Executor own;
  std::atomic<int> received{0};
  std::thread::id served_on;
  std::unique_ptr<Node> node;
  std::shared_ptr<Subscription<std_msgs::msg::String>> sub;
  {
    const ExecutorScope scope(context, own);
    EXPECT_EQ(&context.executor(), &own);
    node = std::make_unique<Node>(context, NodeOptions{"scoped", "/", {}});
    node->finishParameters();
    sub = node->createSubscription<std_msgs::msg::String>(
        "/scoped_chatter", Qos::latched(1),
        [&](const std::shared_ptr<const std_msgs::msg::String>&) {
          served_on = std::this_thread::get_id();
          ++received;
        });
  }
  EXPECT_NE(&context.executor(), &own) << "the scope ended";
  EXPECT_EQ(&node->executor(), &own) << "a node keeps the executor it was created with";
  std::thread other(
      [&] { EXPECT_NE(&context.executor(), &own) << "a scope binds only its own thread"; });
  other.join();

  std::thread::id spinner_id;
  std::thread spinner([&] {
    spinner_id = std::this_thread::get_id();
    const ExecutorScope scope(context, own);
    own.spinUntil([&] { return received.load() > 0; }, std::chrono::seconds(30));
  });
  Node publisher_node(context, NodeOptions{"publisher", "/", {}});
  publisher_node.finishParameters();
  auto pub =
      publisher_node.createPublisher<std_msgs::msg::String>("/scoped_chatter", Qos::latched(1));
  std_msgs::msg::String hello;
  hello.data("hello");
  pub->publish(hello);
  spinner.join();
  EXPECT_EQ(received.load(), 1);
  EXPECT_EQ(served_on, spinner_id);
  sub.reset();
  node.reset();
}

}  // namespace
}  // namespace orchard_nav::ros
