// Interop with a second DDS vendor: Twist, Odometry, PointCloud2 (also 1 MiB, fragmented) and
// Path go from our Fast DDS layer to a Cyclone DDS C peer and back. The peer decodes each
// sample with Cyclone's own generated types and prints key fields, so the test checks the
// payload layout both ways (not just a byte echo), and it prints what Cyclone's built-in
// discovery topics say about our endpoints and participant (type names, USER_DATA).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <regex>

#include "child_process.hpp"
#include "orchard_nav/msgs/type_registry.hpp"
#include "orchard_nav/ros/node.hpp"
#include "peer_log.hpp"
#include "sample_messages.hpp"

namespace orchard_nav {
namespace {

/// 32-bit FNV-1a (offset basis 2166136261, prime 16777619), as the peer hashes data bytes.
std::uint32_t fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint32_t h = 2166136261u;
  for (const std::uint8_t b : bytes) h = (h ^ b) * 16777619u;
  return h;
}

/// Fields a RECV line must show: numbers compared exactly after strtod (the peer prints
/// doubles with %.17g, which round-trips), texts compared as strings.
struct Decoded {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
};

void expectDecoded(const std::map<std::string, std::string>* got, const Decoded& want,
                   const std::string& what) {
  ASSERT_NE(got, nullptr) << "the peer printed no RECV line for " << what;
  for (const auto& [key, value] : want.numbers) {
    ASSERT_EQ(got->count(key), 1u) << what << " lacks " << key;
    EXPECT_EQ(std::strtod(got->at(key).c_str(), nullptr), value) << what << " " << key;
  }
  for (const auto& [key, value] : want.texts) {
    ASSERT_EQ(got->count(key), 1u) << what << " lacks " << key;
    EXPECT_EQ(got->at(key), value) << what << " " << key;
  }
}

Decoded decodedTwist(const geometry_msgs::msg::Twist& t) {
  return {{{"linear.x", t.linear().x()},
           {"linear.y", t.linear().y()},
           {"linear.z", t.linear().z()},
           {"angular.x", t.angular().x()},
           {"angular.y", t.angular().y()},
           {"angular.z", t.angular().z()}},
          {}};
}

Decoded decodedOdometry(const nav_msgs::msg::Odometry& o) {
  const auto& pose = o.pose().pose();
  return {{{"sec", o.header().stamp().sec()},
           {"nanosec", o.header().stamp().nanosec()},
           {"pose.x", pose.position().x()},
           {"pose.y", pose.position().y()},
           {"pose.z", pose.position().z()},
           {"pose.qx", pose.orientation().x()},
           {"pose.qw", pose.orientation().w()},
           {"cov0", o.pose().covariance()[0]},
           {"cov35", o.pose().covariance()[35]},
           {"twist.linear.x", o.twist().twist().linear().x()},
           {"twist.angular.z", o.twist().twist().angular().z()},
           {"twist.cov0", o.twist().covariance()[0]},
           {"twist.cov35", o.twist().covariance()[35]}},
          {{"frame", o.header().frame_id()}, {"child", o.child_frame_id()}}};
}

Decoded decodedPointCloud2(const sensor_msgs::msg::PointCloud2& c) {
  Decoded d{{{"sec", c.header().stamp().sec()},
             {"height", c.height()},
             {"width", c.width()},
             {"fields", static_cast<double>(c.fields().size())},
             {"is_bigendian", c.is_bigendian() ? 1 : 0},
             {"point_step", c.point_step()},
             {"row_step", c.row_step()},
             {"data_len", static_cast<double>(c.data().size())},
             {"data_first", c.data().front()},
             {"data_last", c.data().back()},
             {"data_fnv", fnv1a(c.data())},
             {"is_dense", c.is_dense() ? 1 : 0}},
            {{"frame", c.header().frame_id()}}};
  for (std::size_t i = 0; i < c.fields().size(); ++i) {
    const auto& f = c.fields()[i];
    d.texts["field" + std::to_string(i)] = f.name() + "/" + std::to_string(f.offset()) + "/" +
                                           std::to_string(f.datatype()) + "/" +
                                           std::to_string(f.count());
  }
  return d;
}

Decoded decodedPath(const nav_msgs::msg::Path& p) {
  const auto& last = p.poses().back();
  return {{{"poses", static_cast<double>(p.poses().size())},
           {"last.sec", last.header().stamp().sec()},
           {"last.nanosec", last.header().stamp().nanosec()},
           {"last.x", last.pose().position().x()},
           {"last.y", last.pose().position().y()},
           {"last.z", last.pose().position().z()},
           {"last.w", last.pose().orientation().w()}},
          {{"frame", p.header().frame_id()},
           {"first.frame", p.poses().front().header().frame_id()},
           {"last.frame", last.header().frame_id()}}};
}

class CycloneInteropTest : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = test::testDomainId(3);
    log_path_ =
        ::testing::TempDir() + "orchard_nav_cyclone_peer_" + std::to_string(getpid()) + ".log";
    // exec: the shell becomes the peer, so SIGTERM reaches the peer itself.
    peer_ = std::make_unique<test::ChildProcess>(
        std::vector<std::string>{"/bin/sh", "-c",
                                 "exec '" CYCLONE_PEER_PATH "' > '" + log_path_ + "'"},
        std::vector<std::string>{"ROS_DOMAIN_ID=" + std::to_string(domain_)});
    context_ = std::make_unique<ros::Context>(ros::ContextOptions{domain_, false, 8u << 20});
    node_ = std::make_unique<ros::Node>(*context_, ros::NodeOptions{"cyclone_tester", "/", {}});
    node_->finishParameters();
  }
  void TearDown() override {
    // Everything holding an endpoint goes before the context that owns the DDS entities.
    timer_.reset();
    matched_.clear();
    done_.clear();
    resend_.clear();
    keep_.clear();
    node_.reset();
    context_.reset();
    EXPECT_EQ(peer_->stop(), 0) << "the Cyclone peer should exit cleanly on SIGTERM";
    if (HasFailure()) {
      std::ifstream in(log_path_);
      std::cout << "--- Cyclone peer output ---\n" << in.rdbuf() << "\n";
    }
    std::remove(log_path_.c_str());
  }

  /// Publisher on /cyclone/in/<name>, subscription on /cyclone/out/<name>; every sample that
  /// comes back must equal one of `samples`, and marks that one as returned.
  template <typename M>
  void addEcho(const std::string& name, std::vector<M> samples) {
    auto returned = std::make_shared<std::vector<bool>>(samples.size(), false);
    auto pub = node_->createPublisher<M>("/cyclone/in/" + name, ros::Qos::defaults());
    auto sub = node_->createSubscription<M>(
        "/cyclone/out/" + name, ros::Qos::defaults(),
        [name, samples, returned](const std::shared_ptr<const M>& msg) {
          bool known = false;
          for (std::size_t i = 0; i < samples.size(); ++i) {
            if (*msg == samples[i]) (*returned)[i] = known = true;
          }
          EXPECT_TRUE(known) << name << " came back changed";
        });
    matched_.push_back(
        [pub, sub] { return pub->matchedSubscriptions() > 0 && sub->matchedPublishers() > 0; });
    resend_.push_back([pub, samples, returned] {
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!(*returned)[i]) pub->publish(samples[i]);
      }
    });
    done_.push_back([returned] {
      for (const bool r : *returned) {
        if (!r) return false;
      }
      return true;
    });
    keep_.push_back(pub);
    keep_.push_back(sub);
  }

  void addAllEchoes() {
    addEcho("twist", std::vector{test::sampleTwist(3)});
    addEcho("odometry", std::vector{test::sampleOdometry(3)});
    // 1000 points (16 KB, one datagram) and 65536 points (1 MiB, fragmented both ways).
    addEcho("point_cloud2",
            std::vector{test::samplePointCloud2(3), test::samplePointCloud2(4, 64 * 1024)});
    addEcho("path", std::vector{test::samplePath(3)});
  }

  static bool all(const std::vector<std::function<bool()>>& conditions) {
    for (const auto& c : conditions) {
      if (!c()) return false;
    }
    return true;
  }

  int domain_ = 0;
  std::string log_path_;
  std::unique_ptr<test::ChildProcess> peer_;
  std::unique_ptr<ros::Context> context_;
  std::unique_ptr<ros::Node> node_;
  std::vector<std::shared_ptr<void>> keep_;
  std::unique_ptr<ros::Timer> timer_;
  std::vector<std::function<bool()>> matched_, done_;
  std::vector<std::function<void()>> resend_;
};

TEST_F(CycloneInteropTest, SamplesComeBackEqualAndCycloneDecodesWhatWeSent) {
  addAllEchoes();
  ASSERT_TRUE(
      context_->executor().spinUntil([&] { return all(matched_); }, std::chrono::seconds(20)))
      << "the Cyclone peer's endpoints did not all match ours (type name or QoS mismatch?)";
  // The peer's writer may match our reader later than our writer matched its reader, so what
  // has not come back is sent again every 0.5 s.
  const auto resend = [&] {
    for (auto& r : resend_) r();
  };
  resend();
  timer_ = node_->createTimer(std::chrono::milliseconds(500), resend);
  context_->executor().spinUntil([&] { return all(done_); }, std::chrono::seconds(20));
  const char* names[] = {"twist", "odometry", "point_cloud2", "path"};
  for (std::size_t i = 0; i < done_.size(); ++i) {
    EXPECT_TRUE(done_[i]()) << names[i] << ": not every sample came back equal";
  }

  // Each line is flushed before the peer writes the sample back, so it is in the file now.
  const auto log = test::PeerLog::read(log_path_);
  expectDecoded(log.lastReceived("twist"), decodedTwist(test::sampleTwist(3)), "twist");
  expectDecoded(log.lastReceived("odometry"), decodedOdometry(test::sampleOdometry(3)), "odometry");
  expectDecoded(log.lastReceived("point_cloud2", "width", "1000"),
                decodedPointCloud2(test::samplePointCloud2(3)), "point_cloud2 (1000 points)");
  expectDecoded(log.lastReceived("point_cloud2", "width", "65536"),
                decodedPointCloud2(test::samplePointCloud2(4, 64 * 1024)),
                "point_cloud2 (65536 points)");
  expectDecoded(log.lastReceived("path"), decodedPath(test::samplePath(3)), "path");
}

TEST_F(CycloneInteropTest, CycloneDiscoverySeesRosTypeNamesTypeHashesAndEnclave) {
  addAllEchoes();
  struct Expected {
    std::string name, type, hash;
  };
  // Twist's hash is the REP 2011 test vector of docs/design.md; the other three are the hashes
  // ROS 2 Jazzy reports (`ros2 topic info -v`), and our registry must compute the same.
  const std::vector<Expected> expected = {
      {"twist", "geometry_msgs::msg::dds_::Twist_",
       "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a"},
      {"odometry", "nav_msgs::msg::dds_::Odometry_",
       "RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0"},
      {"point_cloud2", "sensor_msgs::msg::dds_::PointCloud2_",
       "RIHS01_9198cabf7da3796ae6fe19c4cb3bdd3525492988c70522628af5daa124bae2b5"},
      {"path", "nav_msgs::msg::dds_::Path_",
       "RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b"}};
  const auto& types = msgs::builtinTypes();
  EXPECT_EQ(types.typeHash("nav_msgs/msg/Odometry"), expected[1].hash);
  EXPECT_EQ(types.typeHash("sensor_msgs/msg/PointCloud2"), expected[2].hash);
  EXPECT_EQ(types.typeHash("nav_msgs/msg/Path"), expected[3].hash);

  const auto find = [](const test::PeerLog& log, const std::string& kind,
                       const std::string& topic) -> const test::PeerLog::Endpoint* {
    for (const auto& e : log.endpoints) {
      if (e.kind == kind && e.topic == topic) return &e;
    }
    return nullptr;
  };
  test::PeerLog log;
  const auto complete = [&] {
    log = test::PeerLog::read(log_path_);
    for (const auto& e : expected) {
      if (!find(log, "pub", "rt/cyclone/in/" + e.name)) return false;
      if (!find(log, "sub", "rt/cyclone/out/" + e.name)) return false;
    }
    const std::string ours = log.endpoints.front().participant;
    for (const auto& [key, user_data] : log.participants) {
      if (key == ours) return true;
    }
    return false;
  };
  // The file is polled: a no-op timer makes spinUntil re-check every 100 ms.
  timer_ = node_->createTimer(std::chrono::milliseconds(100), [] {});
  ASSERT_TRUE(context_->executor().spinUntil(complete, std::chrono::seconds(20)))
      << "Cyclone's built-in topics did not report all our endpoints and our participant";

  const std::regex hash_format("typehash=RIHS01_[0-9a-f]{64};");
  for (const auto& e : expected) {
    for (const auto& [kind, topic] : {std::pair<std::string, std::string>{"pub", "rt/cyclone/in/"},
                                      {"sub", "rt/cyclone/out/"}}) {
      const auto* endpoint = find(log, kind, topic + e.name);
      ASSERT_NE(endpoint, nullptr);
      EXPECT_EQ(endpoint->type, e.type) << kind << " " << topic << e.name;
      EXPECT_TRUE(std::regex_match(endpoint->user_data, hash_format))
          << kind << " " << topic << e.name << ": " << endpoint->user_data;
      EXPECT_EQ(endpoint->user_data, "typehash=" + e.hash + ";") << kind << " " << topic << e.name;
    }
  }
  // All our endpoints belong to one participant (one per process), announced once, with the
  // USER_DATA rmw gives a participant.
  const std::string ours = find(log, "pub", "rt/cyclone/in/twist")->participant;
  for (const auto& e : log.endpoints) {
    if (e.topic.rfind("rt/cyclone/", 0) == 0) {
      EXPECT_EQ(e.participant, ours) << e.kind << " " << e.topic;
    }
  }
  std::vector<std::string> our_user_data;
  for (const auto& [key, user_data] : log.participants) {
    if (key == ours) our_user_data.push_back(user_data);
  }
  ASSERT_EQ(our_user_data.size(), 1u) << "our participant announced once";
  EXPECT_EQ(our_user_data[0], "enclave=/;");
}

}  // namespace
}  // namespace orchard_nav
