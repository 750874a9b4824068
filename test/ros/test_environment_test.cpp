// The test environment (test_environment.hpp): this process sees none of the shell's ROS, DDS
// or orchard_nav variables, holds its ROS_DOMAIN_ID, and a child given a variable gets that
// value rather than the inherited one. scripts/test_in_ros_shell.sh runs the suite with those
// variables exported to hostile values, where these assertions are the ones that would fail.
#include "test_environment.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "child_process.hpp"

extern char** environ;

namespace orchard_nav::test {
namespace {

TEST(TestEnvironment, ShellVariablesAreCleared) {
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    if (name == "ROS_DOMAIN_ID") continue;
    EXPECT_FALSE(isShellVariable(name)) << entry << " reached the test process";
  }
}

TEST(TestEnvironment, DomainIsTheProcessLease) {
  const char* domain = std::getenv("ROS_DOMAIN_ID");
  ASSERT_NE(domain, nullptr);
  EXPECT_EQ(std::string(domain), std::to_string(processDomainId()));
  EXPECT_GE(processDomainId(), DomainLease::kFirst);
  EXPECT_LT(processDomainId(), DomainLease::kFirst + DomainLease::kCount);
}

TEST(TestEnvironment, LeasedDomainsAreDistinct) {
  EXPECT_NE(testDomainId(1), testDomainId(2));
  EXPECT_NE(testDomainId(1), processDomainId());
  EXPECT_EQ(testDomainId(1), testDomainId(1));
}

TEST(TestEnvironment, ClassifiesVariables) {
  for (const char* name :
       {"ROS_DOMAIN_ID", "ROS_LOCALHOST_ONLY", "ROS_AUTOMATIC_DISCOVERY_RANGE", "ROS_STATIC_PEERS",
        "ROS_DISCOVERY_SERVER", "ROS_SECURITY_ENABLE", "FASTRTPS_DEFAULT_PROFILES_FILE",
        "FASTDDS_DEFAULT_PROFILES_FILE", "CYCLONEDDS_URI", "ORCHARD_NAV_SHM", "SKIP_DEFAULT_XML"}) {
    EXPECT_TRUE(isShellVariable(name)) << name;
  }
  for (const char* name : {"PATH", "HOME", "LD_LIBRARY_PATH", "XROS_DOMAIN_ID"}) {
    EXPECT_FALSE(isShellVariable(name)) << name;
  }
}

// The child's whole environment, as /usr/bin/env prints it.
std::string childEnvironment(const std::vector<std::string>& extra_env) {
  const std::string log = ::testing::TempDir() + "orchard_nav_env_" + std::to_string(getpid());
  {
    ChildProcess child({"/usr/bin/env"}, extra_env, log);
    EXPECT_EQ(child.wait(std::chrono::seconds(10)), 0);
  }
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(log.c_str());
  return "\n" + text.str();
}

TEST(TestEnvironment, ChildGetsTheGivenValueOnce) {
  const std::string env = childEnvironment({"ROS_DOMAIN_ID=5"});
  EXPECT_NE(env.find("\nROS_DOMAIN_ID=5\n"), std::string::npos) << env;
  EXPECT_EQ(env.find("\nROS_DOMAIN_ID=" + std::to_string(processDomainId()) + "\n"),
            std::string::npos)
      << env;
}

TEST(TestEnvironment, ChildInheritsTheLease) {
  const std::string env = childEnvironment({});
  EXPECT_NE(env.find("\nROS_DOMAIN_ID=" + std::to_string(processDomainId()) + "\n"),
            std::string::npos)
      << env;
  EXPECT_EQ(env.find("\nROS_LOCALHOST_ONLY="), std::string::npos) << env;
}

}  // namespace
}  // namespace orchard_nav::test
