// A ROS_DOMAIN_ID owned by this test process for its whole life. An id derived from the pid
// alone lets two ctest processes land on the same domain and see each other's nodes; a
// DomainLease instead claims the id with an exclusive, non-blocking flock() on
// /tmp/orchard_nav_domain_<id>.lock and moves on to the next id while one is held. The kernel
// drops the lock when the process ends (also on kill -9 or a crash), so a stale file never
// blocks an id. The descriptor is close-on-exec: child processes do not inherit the lock.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace orchard_nav::test {

class DomainLease {
 public:
  /// Ids handed out: [kFirst, kFirst + kCount).
  static constexpr int kFirst = 10;
  static constexpr int kCount = 200;

  /// Claims the first free id, starting from one derived from the pid (so that concurrent
  /// processes rarely contend for the same lock file first).
  /// @throws std::runtime_error if every id is held.
  DomainLease() {
    const int start = static_cast<int>(static_cast<unsigned>(getpid()) % kCount);
    for (int i = 0; i < kCount; ++i) {
      const int id = kFirst + (start + i) % kCount;
      const std::string path = "/tmp/orchard_nav_domain_" + std::to_string(id) + ".lock";
      const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        fd_ = fd;
        id_ = id;
        return;
      }
      ::close(fd);
    }
    throw std::runtime_error("DomainLease: every ROS domain id in [10, 210) is held");
  }
  ~DomainLease() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;

  int id() const { return id_; }
  /// "ROS_DOMAIN_ID=<id>", for a child's environment.
  std::string env() const { return "ROS_DOMAIN_ID=" + std::to_string(id_); }
  /// "ORCHARD_NAV_DOMAIN_LOCK_HELD=<id>", for a child that claims its domain itself
  /// (`orchard_nav run`, the soak programs: orchard_nav/ros/domain_lock.hpp): this lease holds it.
  std::string heldEnv() const { return "ORCHARD_NAV_DOMAIN_LOCK_HELD=" + std::to_string(id_); }

 private:
  int fd_ = -1;
  int id_ = -1;
};

}  // namespace orchard_nav::test
