// The static initializer that isolates a test process from the shell (test_environment.hpp).
#include "test_environment.hpp"

#include <cstdlib>
#include <sstream>

#include "domain_lease.hpp"

extern char** environ;

namespace orchard_nav::test {

bool isShellVariable(const std::string& name) {
  for (const std::string& prefix : shellPrefixes()) {
    if (name.compare(0, prefix.size(), prefix) == 0) return true;
  }
  for (const std::string& exact : shellNames()) {
    if (name == exact) return true;
  }
  return false;
}

int processDomainId() {
  static const DomainLease lease;
  return lease.id();
}

namespace {

std::vector<std::string> keptNames() {
  std::vector<std::string> kept;
  const char* list = std::getenv("ORCHARD_NAV_TEST_ENV");
  if (list == nullptr) return kept;
  std::istringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (!name.empty()) kept.push_back(name);
  }
  return kept;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  for (const std::string& n : names) {
    if (n == name) return true;
  }
  return false;
}

// Runs before main(), while the process has one thread: setenv/unsetenv are safe here.
struct IsolateFromShell {
  IsolateFromShell() {
    const std::vector<std::string> kept = keptNames();
    std::vector<std::string> cleared;
    for (char** e = environ; *e != nullptr; ++e) {
      const std::string entry(*e);
      const std::string name = entry.substr(0, entry.find('='));
      if (isShellVariable(name) && !contains(kept, name)) cleared.push_back(name);
    }
    for (const std::string& name : cleared) ::unsetenv(name.c_str());
    if (!contains(kept, "ROS_DOMAIN_ID")) {
      ::setenv("ROS_DOMAIN_ID", std::to_string(processDomainId()).c_str(), 1);
    }
  }
};

const IsolateFromShell isolate_from_shell;

}  // namespace
}  // namespace orchard_nav::test
