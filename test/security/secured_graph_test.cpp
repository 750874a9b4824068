// DDS-Security end to end: orchard_nav_sim as a separate process in Enforce mode with its
// enclave from a keystore made by scripts/make_keystore.sh, and test participants with good,
// foreign, limited or no credentials. The robot's motion is read from sim/ground_truth by a
// participant allowed to read it; every "cannot drive" check has a positive control (the
// /test/driver enclave does move the robot) so that a silent sim cannot pass it.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "keystores.hpp"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "secure_participant.hpp"
#include "sensor_msgs/msg/PointCloud2PubSubTypes.h"

namespace orchard_nav::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using TwistType = geometry_msgs::msg::TwistPubSubType;
using OdometryType = nav_msgs::msg::OdometryPubSubType;

dds::DataReader* readOdometry(TestParticipant& p, const std::string& topic,
                              std::function<void(const nav_msgs::msg::Odometry&)> on_sample) {
  return p.reader<OdometryType, nav_msgs::msg::Odometry>(topic, std::move(on_sample));
}

dds::DataReader* readCloud(TestParticipant& p, const std::string& topic) {
  return p.reader<sensor_msgs::msg::PointCloud2PubSubType, sensor_msgs::msg::PointCloud2>(
      topic, [](const sensor_msgs::msg::PointCloud2&) {});
}

const auto* const kKeystores = ::testing::AddGlobalTestEnvironment(new Keystores);

// The secured sim (Enforce, its own enclave) on the leased domain.
class SecuredSim {
 public:
  explicit SecuredSim(const std::string& enclave = "/orchard_nav/sim",
                      const fs::path& keystore = Keystores::robot(),
                      std::vector<std::string> extra_env = {}) {
    log_ = (Keystores::root() / ("sim" + std::to_string(++count_) + ".log")).string();
    // The first of two definitions wins in getenv: `extra_env` overrides the defaults.
    std::vector<std::string> env = std::move(extra_env);
    for (const std::string& v : {Keystores::lease().env(), std::string("ROS_SECURITY_ENABLE=true"),
                                 std::string("ROS_SECURITY_STRATEGY=Enforce"),
                                 "ROS_SECURITY_KEYSTORE=" + keystore.string()}) {
      env.push_back(v);
    }
    child_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{SIM_PATH, "--ros-args", "--params-file", PARAMS_DIR "/sim.yaml",
                                 "-p", "world_file:=" PARAMS_DIR "/worlds/open_field.yaml", "-p",
                                 "lidar_enabled:=false", "--enclave", enclave},
        env, log_);
  }
  ChildProcess& process() { return *child_; }
  std::string log() const { return readFile(log_); }

 private:
  static inline int count_ = 0;
  std::string log_;
  std::unique_ptr<ChildProcess> child_;
};

// The robot's true pose as a participant with read access sees it.
class Watcher {
 public:
  Watcher()
      : participant_(Keystores::lease().id(),
                     Keystores::enclave(Keystores::robot(), "/test/mission").string()) {
    reader_ =
        readOdometry(participant_, "rt/sim/ground_truth", [this](const nav_msgs::msg::Odometry& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          x_ = m.pose().pose().position().x();
        });
  }
  bool ok() const { return reader_ != nullptr; }
  std::optional<double> x() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return x_;
  }
  /// Waits until the pose is known (the secured handshake can take a few seconds).
  std::optional<double> waitX(std::chrono::seconds timeout = 20s) const {
    for (auto end = std::chrono::steady_clock::now() + timeout;
         std::chrono::steady_clock::now() < end; std::this_thread::sleep_for(100ms)) {
      if (x()) return x();
    }
    return std::nullopt;
  }

 private:
  TestParticipant participant_;
  dds::DataReader* reader_ = nullptr;
  mutable std::mutex mutex_;
  std::optional<double> x_;
};

// Publishes 0.5 m/s forward on rt/cmd_vel at 20 Hz for `duration` (writer must exist).
void drive(dds::DataWriter& writer, std::chrono::milliseconds duration) {
  geometry_msgs::msg::Twist forward;
  forward.linear().x(0.5);
  for (auto end = std::chrono::steady_clock::now() + duration;
       std::chrono::steady_clock::now() < end; std::this_thread::sleep_for(50ms)) {
    writer.write(&forward);
  }
}

TEST(SecuredGraph, OnlyAuthorisedParticipantsSeeTopicsAndDrive) {
  SecuredSim sim;
  Watcher watcher;
  ASSERT_TRUE(watcher.ok());
  const auto x0 = watcher.waitX();
  ASSERT_TRUE(x0.has_value()) << "the secured sim's ground truth never reached a participant "
                                 "with credentials; sim log:\n"
                              << sim.log();

  // A plain participant: no security at all.
  TestParticipant plain(Keystores::lease().id(), "");
  int plain_odom = 0;
  ASSERT_NE(readOdometry(plain, "rt/odom", [&](const auto&) { ++plain_odom; }), nullptr);
  dds::DataWriter* plain_cmd = plain.writer<TwistType>("rt/cmd_vel");
  ASSERT_NE(plain_cmd, nullptr);
  // A participant with a valid certificate from another CA, allowed to drive by its own CA.
  TestParticipant foreign(Keystores::lease().id(),
                          Keystores::enclave(Keystores::foreign(), "/test/driver").string());
  dds::DataWriter* foreign_cmd = foreign.writer<TwistType>("rt/cmd_vel");
  ASSERT_NE(foreign_cmd, nullptr);
  drive(*plain_cmd, 2s);
  drive(*foreign_cmd, 2s);
  EXPECT_EQ(plain_odom, 0);
  EXPECT_TRUE(plain.discoveredRosTopics().empty())
      << "an unauthenticated participant discovered " << *plain.discoveredRosTopics().begin();
  EXPECT_TRUE(foreign.discoveredRosTopics().empty())
      << "a participant of another CA discovered " << *foreign.discoveredRosTopics().begin();
  ASSERT_TRUE(watcher.x().has_value());
  EXPECT_NEAR(*watcher.x(), *x0, 0.01) << "the robot moved on an unauthenticated /cmd_vel";

  // A valid identity allowed only to subscribe /odom: reads odometry, nothing else.
  TestParticipant reader(Keystores::lease().id(),
                         Keystores::enclave(Keystores::robot(), "/test/odom_reader").string());
  std::atomic<int> odom{0};
  ASSERT_NE(readOdometry(reader, "rt/odom", [&](const auto&) { ++odom; }), nullptr);
  EXPECT_EQ(reader.writer<TwistType>("rt/cmd_vel"), nullptr);
  EXPECT_EQ(readOdometry(reader, "rt/sim/ground_truth", [](const auto&) {}), nullptr);
  EXPECT_EQ(readCloud(reader, "rt/ouster/points"), nullptr);
  for (int i = 0; i < 200 && odom == 0; ++i) std::this_thread::sleep_for(100ms);
  EXPECT_GT(odom.load(), 0) << "the odom reader got no /odom";

  // Positive control: the driver enclave moves the robot.
  TestParticipant driver(Keystores::lease().id(),
                         Keystores::enclave(Keystores::robot(), "/test/driver").string());
  dds::DataWriter* cmd = driver.writer<TwistType>("rt/cmd_vel");
  ASSERT_NE(cmd, nullptr);
  drive(*cmd, 6s);
  EXPECT_GT(*watcher.x() - *x0, 0.3) << "the authorised driver did not move the robot";
}

// Enforce mode refuses to start: exit status 1 and a message that says why.
void expectRefused(SecuredSim& sim, const std::string& expected_message) {
  const int status = sim.process().wait(30s);
  EXPECT_EQ(status, 1) << sim.log();
  EXPECT_NE(sim.log().find(expected_message), std::string::npos) << sim.log();
}

TEST(SecuredGraph, EnforceWithoutCredentialsExitsNonZero) {
  SecuredSim missing("/orchard_nav/no_such_node");
  expectRefused(missing, "refusing to start without credentials");
  SecuredSim no_keystore("/orchard_nav/sim", Keystores::root() / "nowhere");
  expectRefused(no_keystore, "SECURITY ERROR");
}

TEST(SecuredGraph, TamperedPermissionsExpiredCertificateAndOtherCaAreRefused) {
  SecuredSim tampered("/test/tampered");
  expectRefused(tampered, "could not create a secured participant");
  SecuredSim expired("/test/expired");
  expectRefused(expired, "could not create a secured participant");
  // The sim's own certificate and key from the foreign keystore, the robot's CAs.
  const fs::path mixed = Keystores::enclave(Keystores::robot(), "/test/mixed");
  fs::create_directories(mixed);
  const fs::path sim_dir = Keystores::enclave(Keystores::robot(), "/orchard_nav/sim");
  const fs::path foreign_dir = Keystores::enclave(Keystores::foreign(), "/orchard_nav/sim");
  for (const char* f :
       {"identity_ca.cert.pem", "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"}) {
    fs::copy_file(sim_dir / f, mixed / f, fs::copy_options::overwrite_existing);
  }
  for (const char* f : {"cert.pem", "key.pem"}) {
    fs::copy_file(foreign_dir / f, mixed / f, fs::copy_options::overwrite_existing);
  }
  SecuredSim other_ca("/test/mixed");
  expectRefused(other_ca, "could not create a secured participant");
}

TEST(SecuredGraph, PermissiveWithoutCredentialsStartsUnsecuredWithAWarning) {
  SecuredSim sim("/orchard_nav/no_such_node", Keystores::robot(),
                 {"ROS_SECURITY_STRATEGY=Permissive"});
  // Still running after the participant would have been created, and reachable unsecured.
  TestParticipant plain(Keystores::lease().id(), "");
  std::atomic<int> odom{0};
  ASSERT_NE(readOdometry(plain, "rt/odom", [&](const auto&) { ++odom; }), nullptr);
  for (int i = 0; i < 200 && odom == 0; ++i) std::this_thread::sleep_for(100ms);
  EXPECT_GT(odom.load(), 0) << sim.log();
  EXPECT_TRUE(sim.process().running());
  EXPECT_NE(sim.log().find("UNSECURED"), std::string::npos) << sim.log();
}

}  // namespace
}  // namespace orchard_nav::test
