// The Context's destructor checks what Fast DDS returns: a DataReader left behind (an entity
// that outlived its owner) makes deleting the subscriber fail; the destructor names it on stderr
// and still deletes everything, so the process neither leaks the participant nor crashes.
#include <gtest/gtest.h>

#include <fastdds/dds/subscriber/DataReader.hpp>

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

}  // namespace
}  // namespace orchard_nav::ros
