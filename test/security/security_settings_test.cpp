// The SROS2 environment, enclave lookup and participant properties (security.hpp) against
// rcl's and rmw_fastrtps Jazzy's rules, on a keystore laid out in a temporary directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "orchard_nav/ros/ros_args.hpp"
#include "orchard_nav/ros/security.hpp"

namespace orchard_nav::ros {
namespace {

namespace fs = std::filesystem;

struct FakeEnv {
  std::map<std::string, std::string> vars;
  std::function<const char*(const char*)> fn() const {
    return [this](const char* name) -> const char* {
      const auto it = vars.find(name);
      return it == vars.end() ? nullptr : it->second.c_str();
    };
  }
};

// KEYSTORE/enclaves/<enclave>/ with the six files rmw_dds_common requires (contents do not
// matter to the lookup).
fs::path makeEnclave(const fs::path& keystore, const std::string& relative) {
  const fs::path dir = keystore / "enclaves" / relative;
  fs::create_directories(dir);
  for (const char* f : {"identity_ca.cert.pem", "cert.pem", "key.pem", "permissions_ca.cert.pem",
                        "governance.p7s", "permissions.p7s"}) {
    std::ofstream(dir / f) << "x";
  }
  return dir;
}

std::string property(const eprosima::fastrtps::rtps::PropertyPolicy& p, const std::string& name) {
  for (const auto& prop : p.properties()) {
    if (prop.name() == name) return prop.value();
  }
  return "<absent>";
}

class SecuritySettingsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    keystore_ = fs::path(::testing::TempDir()) /
                ("keystore_" + std::to_string(::getpid()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(keystore_);
    env_.vars = {{"ROS_SECURITY_ENABLE", "true"},
                 {"ROS_SECURITY_STRATEGY", "Enforce"},
                 {"ROS_SECURITY_KEYSTORE", keystore_.string()}};
  }
  void TearDown() override { fs::remove_all(keystore_); }
  fs::path keystore_;
  FakeEnv env_;
};

TEST_F(SecuritySettingsTest, EnabledOnlyByExactlyTrueAndEnforceOnlyByExactlyEnforce) {
  EXPECT_TRUE(readSecuritySettings("", env_.fn()).enabled);
  EXPECT_TRUE(readSecuritySettings("", env_.fn()).enforce);
  env_.vars["ROS_SECURITY_ENABLE"] = "1";
  env_.vars["ROS_SECURITY_STRATEGY"] = "enforce";
  EXPECT_FALSE(readSecuritySettings("", env_.fn()).enabled);
  EXPECT_FALSE(readSecuritySettings("", env_.fn()).enforce);
  EXPECT_FALSE(readSecuritySettings("", FakeEnv{}.fn()).enabled);
}

TEST_F(SecuritySettingsTest, EnclaveIsTheOverrideThenTheArgumentThenRoot) {
  EXPECT_EQ(readSecuritySettings("", env_.fn()).enclave, "/");
  EXPECT_EQ(readSecuritySettings("/orchard_nav/sim", env_.fn()).enclave, "/orchard_nav/sim");
  env_.vars["ROS_SECURITY_ENCLAVE_OVERRIDE"] = "/other";
  EXPECT_EQ(readSecuritySettings("/orchard_nav/sim", env_.fn()).enclave, "/other");
  env_.vars["ROS_SECURITY_ENCLAVE_OVERRIDE"] = "";  // empty counts as unset, as in rcl
  EXPECT_EQ(readSecuritySettings("/orchard_nav/sim", env_.fn()).enclave, "/orchard_nav/sim");
}

TEST_F(SecuritySettingsTest, SecureRootIsTheEnclaveDirectoryUnderEnclaves) {
  const fs::path dir = makeEnclave(keystore_, "orchard_nav/sim");
  SecuritySettings s = readSecuritySettings("/orchard_nav/sim", env_.fn());
  ASSERT_TRUE(secureRoot(s).has_value());
  EXPECT_EQ(fs::path(*secureRoot(s)), dir);
  s.enclave = "/";
  EXPECT_EQ(fs::path(*secureRoot(s)), keystore_ / "enclaves");
  s.enclave = "/orchard_nav/planner";
  EXPECT_FALSE(secureRoot(s).has_value());
  s.keystore.clear();
  EXPECT_FALSE(secureRoot(s).has_value());
}

TEST_F(SecuritySettingsTest, FilesAreFileUrisAndEveryRequiredOneMustExist) {
  const fs::path dir = makeEnclave(keystore_, "a");
  auto files = securityFiles(dir.string());
  ASSERT_TRUE(files.has_value());
  EXPECT_EQ(files->size(), 6u);
  EXPECT_EQ(files->at("CERTIFICATE"), "file://" + (dir / "cert.pem").generic_string());
  EXPECT_EQ(files->at("GOVERNANCE"), "file://" + (dir / "governance.p7s").generic_string());
  std::ofstream(dir / "crl.pem") << "x";
  EXPECT_EQ(securityFiles(dir.string())->at("CRL"), "file://" + (dir / "crl.pem").string());
  fs::remove(dir / "permissions.p7s");
  EXPECT_FALSE(securityFiles(dir.string()).has_value());
}

TEST_F(SecuritySettingsTest, PropertiesAreTheBuiltinPluginsAsRmwFastrtpsSetsThem) {
  const fs::path dir = makeEnclave(keystore_, "orchard_nav/sim");
  const SecurityPlan plan =
      planSecurity(readSecuritySettings("/orchard_nav/sim", env_.fn()), env_.fn());
  ASSERT_TRUE(plan.secured);
  const auto& p = plan.properties;
  EXPECT_EQ(property(p, "dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(property(p, "dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(property(p, "dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(property(p, "dds.sec.auth.builtin.PKI-DH.identity_ca"),
            "file://" + (dir / "identity_ca.cert.pem").string());
  EXPECT_EQ(property(p, "dds.sec.auth.builtin.PKI-DH.identity_certificate"),
            "file://" + (dir / "cert.pem").string());
  EXPECT_EQ(property(p, "dds.sec.auth.builtin.PKI-DH.private_key"),
            "file://" + (dir / "key.pem").string());
  EXPECT_EQ(property(p, "dds.sec.access.builtin.Access-Permissions.permissions_ca"),
            "file://" + (dir / "permissions_ca.cert.pem").string());
  EXPECT_EQ(property(p, "dds.sec.access.builtin.Access-Permissions.governance"),
            "file://" + (dir / "governance.p7s").string());
  EXPECT_EQ(property(p, "dds.sec.access.builtin.Access-Permissions.permissions"),
            "file://" + (dir / "permissions.p7s").string());
  EXPECT_EQ(property(p, "dds.sec.log.plugin"), "<absent>");
  EXPECT_EQ(property(p, "dds.sec.auth.builtin.PKI-DH.identity_crl"), "<absent>");
}

TEST_F(SecuritySettingsTest, SecurityLogVariablesAreValidatedAndMapped) {
  const fs::path dir = makeEnclave(keystore_, "a");
  const auto files = *securityFiles(dir.string());
  env_.vars["ROS_SECURITY_LOG_VERBOSITY"] = "warn";
  env_.vars["ROS_SECURITY_LOG_PUBLISH"] = "true";
  env_.vars["ROS_SECURITY_LOG_FILE"] = "/tmp/sec.log";
  const auto p = securityProperties(files, env_.fn());
  EXPECT_EQ(property(p, "dds.sec.log.plugin"), "builtin.DDS_LogTopic");
  EXPECT_EQ(property(p, "dds.sec.log.builtin.DDS_LogTopic.logging_level"), "WARNING_LEVEL");
  EXPECT_EQ(property(p, "dds.sec.log.builtin.DDS_LogTopic.distribute"), "true");
  EXPECT_EQ(property(p, "dds.sec.log.builtin.DDS_LogTopic.log_file"), "/tmp/sec.log");
  env_.vars["ROS_SECURITY_LOG_PUBLISH"] = "yes";
  EXPECT_THROW(securityProperties(files, env_.fn()), SecurityError);
  env_.vars["ROS_SECURITY_LOG_PUBLISH"] = "false";
  env_.vars["ROS_SECURITY_LOG_VERBOSITY"] = "LOUD";
  EXPECT_THROW(securityProperties(files, env_.fn()), SecurityError);
}

TEST_F(SecuritySettingsTest, EnforceWithoutCredentialsThrowsNamingWhatIsMissing) {
  try {
    planSecurity(readSecuritySettings("/orchard_nav/sim", env_.fn()), env_.fn());
    FAIL() << "no SecurityError";
  } catch (const SecurityError& e) {
    EXPECT_NE(std::string(e.what()).find("/orchard_nav/sim"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Enforce"), std::string::npos) << e.what();
  }
  fs::create_directories(keystore_ / "enclaves" / "orchard_nav" / "sim");  // no files
  EXPECT_THROW(planSecurity(readSecuritySettings("/orchard_nav/sim", env_.fn()), env_.fn()),
               SecurityError);
  env_.vars.erase("ROS_SECURITY_KEYSTORE");
  EXPECT_THROW(planSecurity(readSecuritySettings("/orchard_nav/sim", env_.fn()), env_.fn()),
               SecurityError);
}

TEST_F(SecuritySettingsTest, PermissiveWithoutCredentialsRunsUnsecuredWithAWarning) {
  env_.vars["ROS_SECURITY_STRATEGY"] = "Permissive";
  const SecurityPlan plan =
      planSecurity(readSecuritySettings("/orchard_nav/sim", env_.fn()), env_.fn());
  EXPECT_FALSE(plan.secured);
  EXPECT_TRUE(plan.properties.properties().empty());
  EXPECT_NE(plan.warning.find("UNSECURED"), std::string::npos) << plan.warning;
  env_.vars["ROS_SECURITY_ENABLE"] = "false";
  const SecurityPlan off =
      planSecurity(readSecuritySettings("/orchard_nav/sim", env_.fn()), env_.fn());
  EXPECT_FALSE(off.secured);
  EXPECT_TRUE(off.warning.empty());
}

TEST(EnclaveArgument, ParsedFromRosArgsAsRclDoes) {
  EXPECT_EQ(parseRosArgs({"--ros-args", "--enclave", "/orchard_nav/sim"}).enclave,
            "/orchard_nav/sim");
  EXPECT_EQ(parseRosArgs({"--ros-args", "-e", "/a/b", "-r", "x:=y"}).enclave, "/a/b");
  EXPECT_EQ(parseRosArgs({"--ros-args", "-r", "x:=y"}).enclave, "");
  EXPECT_THROW(parseRosArgs({"--ros-args", "--enclave"}), std::invalid_argument);
  EXPECT_THROW(parseRosArgs({"--ros-args", "-e", "relative"}), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::ros
