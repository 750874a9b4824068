// The environment every test process and every child it starts run in, independent of the
// shell that ran ctest. A ROS developer's shell exports ROS_DOMAIN_ID, often ROS_LOCALHOST_ONLY,
// ROS_AUTOMATIC_DISCOVERY_RANGE, a Fast DDS profile file or CYCLONEDDS_URI; inherited, they put a
// test's participants and its children on different domains or transports. Every GoogleTest
// executable under test/ links test_environment.cpp (cmake/test_environment.cmake does it for
// each target that links GTest::gtest_main), whose static initializer runs before main():
//  - it unsets every variable whose name starts with one of kShellPrefixes, except those named
//    in ORCHARD_NAV_TEST_ENV (a comma-separated list a test's CTest ENVIRONMENT sets on purpose,
//    e.g. a Fast DDS profile file it tests);
//  - it sets ROS_DOMAIN_ID to processDomainId(), a DomainLease this process holds until it ends.
// In-process participants with the default ContextOptions and every child (which inherits the
// cleaned environment) are then on the leased domain; a child given "ROS_DOMAIN_ID=<id>" gets
// that id (ChildProcess replaces an inherited variable of the same name).
#pragma once

#include <string>
#include <vector>

namespace orchard_nav::test {

/// Name prefixes of the variables that change a participant's or a node's behaviour: ROS 2's
/// (ROS_DOMAIN_ID, ROS_LOCALHOST_ONLY, ROS_AUTOMATIC_DISCOVERY_RANGE, ROS_STATIC_PEERS,
/// ROS_DISCOVERY_SERVER, ROS_SECURITY_*), rmw's and rcutils' logging, Fast DDS's profile files
/// and environment file, Cyclone DDS's configuration, and ours (ORCHARD_NAV_SHM, ...).
inline const std::vector<std::string>& shellPrefixes() {
  static const std::vector<std::string> prefixes = {
      "ROS_", "RMW_", "RCL_", "RCUTILS_", "FASTRTPS_", "FASTDDS_", "CYCLONEDDS_", "ORCHARD_NAV_"};
  return prefixes;
}

/// Exact names outside those prefixes that change Fast DDS's behaviour.
inline const std::vector<std::string>& shellNames() {
  static const std::vector<std::string> names = {"SKIP_DEFAULT_XML"};
  return names;
}

/// Whether `name` is a variable the test environment clears.
bool isShellVariable(const std::string& name);

/// The domain this test process leased when it started (its ROS_DOMAIN_ID).
int processDomainId();

}  // namespace orchard_nav::test
