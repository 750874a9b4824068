// A ROS domain id claimed on this host for the life of the holder, so that runs, soaks and
// tests on one machine never mix their graphs: an exclusive, non-blocking flock() on
// /tmp/orchard_nav_domain_<id>.lock, the lock test/ros/domain_lease.hpp, the soak programs,
// test/ros/with_domain_lease.sh and scripts/docker_check.sh take. The kernel drops it when the
// process ends (also on kill -9), so a stale file never blocks an id. The descriptor is
// close-on-exec: child processes get the id in their environment, not the lock. No DDS here.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

namespace orchard_nav::ros {

class DomainLock {
 public:
  /// Set by a caller that already holds the lock of the id it exports as ROS_DOMAIN_ID
  /// (test/ros/with_domain_lease.sh), so that the program it starts does not fight it.
  static constexpr const char* kHeldByCallerVariable = "ORCHARD_NAV_DOMAIN_LOCK_HELD";

  /// The lock file of `id`.
  static std::string path(int id) {
    return "/tmp/orchard_nav_domain_" + std::to_string(id) + ".lock";
  }

  /// Claims `id`, or returns nothing when another process holds it. An id whose lock the
  /// caller's parent declared held (kHeldByCallerVariable = id) counts as claimed, and so does
  /// one whose lock file cannot be opened at all (no writable /tmp): coordination is then not
  /// possible, and refusing to run would be wrong. The file is opened read-only (flock needs no
  /// write access), so a file another user created still serves.
  static std::optional<DomainLock> tryClaim(int id) {
    const char* held = std::getenv(kHeldByCallerVariable);
    if (held != nullptr && std::to_string(id) == held) return DomainLock(id, -1);
    const int fd = ::open(path(id).c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) return DomainLock(id, -1);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      return std::nullopt;
    }
    return DomainLock(id, fd);
  }

  DomainLock(DomainLock&& other) noexcept : id_(other.id_), fd_(std::exchange(other.fd_, -1)) {}
  DomainLock& operator=(DomainLock&& other) noexcept {
    if (this != &other) {
      release();
      id_ = other.id_;
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  DomainLock(const DomainLock&) = delete;
  DomainLock& operator=(const DomainLock&) = delete;
  ~DomainLock() { release(); }

  int id() const { return id_; }

 private:
  DomainLock(int id, int fd) : id_(id), fd_(fd) {}
  void release() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
    fd_ = -1;
  }

  int id_;
  int fd_;
};

}  // namespace orchard_nav::ros
