// The executor honours KEEP_LAST (executor.hpp): a subscriber whose callback stalls for 2 s
// (2 s, and until the test has published every cloud) while 64 x 2048 clouds (an OS1-64 scan
// with 48-byte points, 6.3 MB) keep coming at 10 Hz
// holds no more than its reader's depth of them, and when it resumes it processes the newest:
// with Delivery::kEverySample the last `depth` clouds in order, with Delivery::kNewestOnly the
// very last one. Samples handed to an unbounded queue on the DDS thread (the executor before
// issue 19) fail both: 15 clouds (95 MB) pile up and the first one processed is the oldest.
// Publisher and subscriber are two participants in this process, the subscriber spun on its
// own thread; the QoS is reliable so that loopback UDP cannot lose a cloud and blur the count.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav {
namespace {

using namespace std::chrono_literals;

constexpr std::uint32_t kWidth = 2048;
constexpr std::uint32_t kHeight = 64;
constexpr std::uint32_t kPointStep = 48;
constexpr long kCloudBytes = static_cast<long>(kWidth) * kHeight * kPointStep;
constexpr int kDepth = 5;
constexpr int kStallAt = 10;      // the cloud whose callback stalls
constexpr int kDuringStall = 15;  // clouds published while it stalls (1.5 s at 10 Hz)
constexpr auto kStall = 2s;
// Under TSan (shadow memory for every byte touched) or ASan (freed blocks kept in quarantine)
// resident memory counts the sanitizer's bookkeeping as well as the clouds the reader holds
// (TSan: 25 clouds' worth for 15 received), so the memory bound is checked in the ordinary
// build only; what is processed after the stall is checked in every build.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr bool kResidentMemoryCountsOnlyClouds = false;
#else
constexpr bool kResidentMemoryCountsOnlyClouds = true;
#endif

long residentBytes() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      long kb = -1;
      fields >> kb;
      return kb * 1024;
    }
  }
  return -1;
}

sensor_msgs::msg::PointCloud2 cloud(int sequence) {
  sensor_msgs::msg::PointCloud2 c;
  c.header().stamp().sec(sequence);
  c.header().frame_id("os_sensor");
  c.height(kHeight);
  c.width(kWidth);
  c.point_step(kPointStep);
  c.row_step(kPointStep * kWidth);
  c.data().assign(static_cast<std::size_t>(kCloudBytes), static_cast<std::uint8_t>(sequence));
  c.is_dense(true);
  return c;
}

class StallTest : public ::testing::TestWithParam<ros::Delivery> {
 protected:
  void SetUp() override {
    const int domain = test::testDomainId(5);
    source_context_ = std::make_unique<ros::Context>(ros::ContextOptions{domain, false, 8u << 20});
    source_ = std::make_unique<ros::Node>(*source_context_, ros::NodeOptions{"source", "/", {}});
    source_->finishParameters();
    publisher_ = source_->createPublisher<sensor_msgs::msg::PointCloud2>(
        "/points", ros::Qos::defaults(kDepth));

    context_ = std::make_unique<ros::Context>(ros::ContextOptions{domain, false, 8u << 20});
    node_ = std::make_unique<ros::Node>(*context_, ros::NodeOptions{"stalled", "/", {}});
    node_->finishParameters();
    subscription_ = node_->createSubscription<sensor_msgs::msg::PointCloud2>(
        "/points", ros::Qos::defaults(kDepth),
        [this](const std::shared_ptr<const sensor_msgs::msg::PointCloud2>& m) {
          const int sequence = m->header().stamp().sec();
          {
            std::lock_guard<std::mutex> lock(mutex_);
            processed_.push_back(sequence);
          }
          if (sequence == kStallAt) {
            // At least kStall, and until every cloud of the stall is out (publishing 6 MB can
            // take longer than 100 ms on a loaded machine).
            stalling_ = true;
            const auto until = std::chrono::steady_clock::now() + kStall;
            while (std::chrono::steady_clock::now() < until || !released_) {
              std::this_thread::sleep_for(10ms);
            }
            stalling_ = false;
          }
        },
        GetParam());
    spinner_ = std::thread([this] { context_->executor().spin(); });
  }
  void TearDown() override {
    released_ = true;  // a failed assertion must not leave the callback stalled
    context_->executor().shutdown();
    spinner_.join();
    subscription_.reset();
    node_.reset();
    context_.reset();
    publisher_.reset();
    source_.reset();
    source_context_.reset();
  }

  std::vector<int> processed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return processed_;
  }
  bool waitFor(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!condition()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(5ms);
    }
    return true;
  }

  std::unique_ptr<ros::Context> source_context_;
  std::unique_ptr<ros::Node> source_;
  std::shared_ptr<ros::Publisher<sensor_msgs::msg::PointCloud2>> publisher_;
  std::unique_ptr<ros::Context> context_;
  std::unique_ptr<ros::Node> node_;
  std::shared_ptr<ros::Subscription<sensor_msgs::msg::PointCloud2>> subscription_;
  std::thread spinner_;
  std::mutex mutex_;
  std::vector<int> processed_;
  std::atomic<bool> stalling_{false};
  std::atomic<bool> released_{false};
};

TEST_P(StallTest, DepthBoundsMemoryAndTheNewestIsProcessedAfterTheStall) {
  ASSERT_TRUE(waitFor(
      [&] {
        return publisher_->matchedSubscriptions() > 0 && subscription_->matchedPublishers() > 0;
      },
      10s));
  // Warm-up, one cloud at a time so that every pool is at its working size.
  sensor_msgs::msg::PointCloud2 message = cloud(0);
  const auto publish = [&](int sequence) {
    message.header().stamp().sec(sequence);
    return publisher_->publish(message);
  };
  for (int sequence = 0; sequence < kStallAt; ++sequence) {
    ASSERT_TRUE(publish(sequence));
    ASSERT_TRUE(
        waitFor([&] { return processed().size() == static_cast<std::size_t>(sequence + 1); }, 5s))
        << "cloud " << sequence << " was not processed";
  }
  ASSERT_TRUE(publish(kStallAt));
  ASSERT_TRUE(waitFor([&] { return stalling_.load(); }, 5s));
  const long before = residentBytes();
  long peak = before;
  const int last = kStallAt + kDuringStall;
  for (int sequence = kStallAt + 1; sequence <= last; ++sequence) {
    std::this_thread::sleep_for(100ms);
    ASSERT_TRUE(publish(sequence));
    peak = std::max(peak, residentBytes());
  }
  std::this_thread::sleep_for(100ms);  // the last cloud reaches the reader
  peak = std::max(peak, residentBytes());
  released_ = true;
  ASSERT_TRUE(waitFor([&] { return !stalling_.load(); }, 5s));
  ASSERT_TRUE(waitFor([&] { return !processed().empty() && processed().back() == last; }, 10s));
  std::this_thread::sleep_for(200ms);  // anything else would come now
  peak = std::max(peak, residentBytes());

  const std::vector<int> all = processed();
  const std::vector<int> after(all.begin() + kStallAt + 1, all.end());
  ASSERT_FALSE(after.empty());
  if (GetParam() == ros::Delivery::kNewestOnly) {
    EXPECT_EQ(after, std::vector<int>{last});
    EXPECT_GE(subscription_->superseded(), static_cast<std::uint64_t>(kDepth - 1));
  } else {
    std::vector<int> newest;
    for (int sequence = last - kDepth + 1; sequence <= last; ++sequence) newest.push_back(sequence);
    EXPECT_EQ(after, newest) << "the reader's KEEP_LAST " << kDepth << " clouds, in order";
  }
  const long growth = peak - before;
  std::printf(
      "stall: resident memory grew by %.1f MB (%.1f clouds of %.1f MB) while %d clouds "
      "came during a %lld s stall, depth %d\n",
      growth / 1e6, static_cast<double>(growth) / kCloudBytes, kCloudBytes / 1e6, kDuringStall,
      static_cast<long long>(kStall.count()), kDepth);
  if (kResidentMemoryCountsOnlyClouds) {
    EXPECT_LE(growth, (kDepth + 3) * kCloudBytes)
        << "more than depth + 3 clouds held during the stall";
  }
}

INSTANTIATE_TEST_SUITE_P(Delivery, StallTest,
                         ::testing::Values(ros::Delivery::kEverySample, ros::Delivery::kNewestOnly),
                         [](const auto& info) {
                           return info.param == ros::Delivery::kNewestOnly ? "NewestOnly"
                                                                           : "EverySample";
                         });

}  // namespace
}  // namespace orchard_nav
