// Helpers for multi-process tests: the runner's ChildProcess, and leased domain ids.
#pragma once

#include <map>
#include <memory>
#include <mutex>

#include "domain_lease.hpp"
#include "orchard_nav/runner/child_process.hpp"

namespace orchard_nav::test {

using runner::ChildProcess;

/// A domain id this test process holds (a DomainLease) until it ends, one per `offset`, so a
/// test that needs two separate graphs asks for two offsets, and concurrent test processes on
/// the machine (another ctest, another worktree) never share a domain.
inline int testDomainId(int offset) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<DomainLease>> leases;
  std::lock_guard<std::mutex> lock(mutex);
  auto& lease = leases[offset];
  if (!lease) lease = std::make_unique<DomainLease>();
  return lease->id();
}

}  // namespace orchard_nav::test
