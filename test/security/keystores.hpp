// The keystores of the DDS-Security tests, made once per test process by
// scripts/make_keystore.sh on the leased domain (registered as a gtest Environment in
// secured_graph_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "domain_lease.hpp"
#include "secure_participant.hpp"

namespace orchard_nav::test {

namespace fs = std::filesystem;

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two keystores on the leased domain: the robot's ("ks", our nodes' and the test enclaves) and
// a foreign one ("other", same enclave names, its own CA); plus an expired enclave and a
// tampered one in the robot's keystore.
class Keystores : public ::testing::Environment {
 public:
  static DomainLease& lease() {
    static DomainLease l;
    return l;
  }
  static fs::path root() {
    return fs::path(::testing::TempDir()) / ("security_" + std::to_string(lease().id()));
  }
  static fs::path robot() { return root() / "ks"; }
  static fs::path foreign() { return root() / "other"; }
  static fs::path enclave(const fs::path& keystore, const std::string& name) {
    return keystore / "enclaves" / name.substr(1);
  }

  void SetUp() override {
    fs::remove_all(root());
    fs::create_directories(root());
    const std::string script = std::string(SOURCE_DIR) + "/scripts/make_keystore.sh ";
    const std::string domain = " --domain " + std::to_string(lease().id());
    const std::string tests =
        " --policy " + std::string(SOURCE_DIR) + "/test/security/test_policy.xml";
    const std::string quiet = " > " + (root() / "make_keystore.log").string() + " 2>&1";
    runOrThrow(script + robot().string() + domain + quiet);
    runOrThrow(script + robot().string() + domain + tests + quiet);
    runOrThrow(script + foreign().string() + domain + tests + quiet);
    runOrThrow(script + foreign().string() + domain + quiet);
    // An enclave whose certificate expired in 2021 (same CA).
    const fs::path expired_policy = root() / "expired_policy.xml";
    std::ofstream(expired_policy)
        << "<policy version=\"0.2.0\"><enclaves><enclave path=\"/test/expired\"><profiles>"
           "<profile ns=\"/\" node=\"expired\"><topics subscribe=\"ALLOW\"><topic>odom</topic>"
           "</topics></profile></profiles></enclave></enclaves></policy>\n";
    runOrThrow(script + robot().string() + domain + " --policy " + expired_policy.string() +
               " --not-before 20200101000000Z --not-after 20210101000000Z" + quiet);
    // The odom reader's permissions with one more topic written into the signed text.
    const fs::path tampered = enclave(robot(), "/test/tampered");
    fs::create_directories(tampered);
    const fs::path reader = enclave(robot(), "/test/odom_reader");
    for (const char* f : {"identity_ca.cert.pem", "cert.pem", "key.pem", "permissions_ca.cert.pem",
                          "governance.p7s"}) {
      fs::copy_file(reader / f, tampered / f, fs::copy_options::overwrite_existing);
    }
    std::string p7s = readFile((reader / "permissions.p7s").string());
    const auto at = p7s.find("<topic>rt/odom</topic>");
    ASSERT_NE(at, std::string::npos);
    p7s.insert(at, "<topic>rt/cmd_vel</topic>");
    std::ofstream(tampered / "permissions.p7s") << p7s;
  }
};

}  // namespace orchard_nav::test
