// The ROS domain a soak program runs on, held for the program's life. A soak runs for minutes
// beside test suites and other runs on the same host; it claims its domain with the same
// exclusive flock() on /tmp/orchard_nav_domain_<id>.lock that test/ros/domain_lease.hpp takes,
// so no test lease lands on the soak's domain while it runs, and a soak started on a domain a
// test (or another soak) holds stops at once with a clear message instead of mixing two graphs.
// The kernel drops the lock when the process ends, also on kill -9. The descriptor is
// close-on-exec: the nodes the soak starts get the id in their environment, not the lock.
#pragma once

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include "orchard_nav/ros/domain_lock.hpp"

namespace orchard_nav::reliability {

class SoakDomain {
 public:
  /// Ids tried when ROS_DOMAIN_ID is not set: [kFirst, kFirst + kCount), as the test leases.
  static constexpr int kFirst = 10;
  static constexpr int kCount = 200;

  /// Claims ROS_DOMAIN_ID when it is set (0–232), else the first free id of the range, and
  /// exports ROS_DOMAIN_ID=<id> to this process, so a ros::Context made afterwards with domain
  /// -1 joins it.
  /// @throws std::runtime_error if ROS_DOMAIN_ID is not a domain id, if its lock is held, or if
  /// every id of the range is held.
  SoakDomain() {
    const char* given = std::getenv("ROS_DOMAIN_ID");
    if (given != nullptr && *given != '\0') {
      char* end = nullptr;
      const long id = std::strtol(given, &end, 10);
      if (*end != '\0' || id < 0 || id > 232) {
        throw std::runtime_error(std::string("ROS_DOMAIN_ID=") + given +
                                 ": expected an integer in [0, 232]");
      }
      lock_ = ros::DomainLock::tryClaim(static_cast<int>(id));
      if (!lock_) {
        throw std::runtime_error("ROS domain " + std::to_string(id) +
                                 " is held by another orchard_nav test or soak on this host (" +
                                 ros::DomainLock::path(static_cast<int>(id)) +
                                 "): export another ROS_DOMAIN_ID or unset it");
      }
    } else {
      for (int i = 0; i < kCount && !lock_; ++i) lock_ = ros::DomainLock::tryClaim(kFirst + i);
      if (!lock_) throw std::runtime_error("every ROS domain id in [10, 210) is held");
    }
    ::setenv("ROS_DOMAIN_ID", std::to_string(lock_->id()).c_str(), 1);
  }

  int id() const { return lock_->id(); }
  /// "ROS_DOMAIN_ID=<id>", for a child's environment (replaces an inherited one).
  std::string env() const { return "ROS_DOMAIN_ID=" + std::to_string(id()); }

 private:
  std::optional<ros::DomainLock> lock_;
};

}  // namespace orchard_nav::reliability
