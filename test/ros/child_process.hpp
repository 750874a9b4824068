// Helpers for multi-process tests: the runner's ChildProcess, and a domain id per test run.
#pragma once

#include <unistd.h>

#include "orchard_nav/runner/child_process.hpp"

namespace orchard_nav::test {

using runner::ChildProcess;

/// A domain id for one test run, so concurrent test runs on a machine do not see each other.
inline int testDomainId(int offset) {
  return static_cast<int>((static_cast<unsigned>(getpid()) + static_cast<unsigned>(offset)) %
                          200u) +
         10;
}

}  // namespace orchard_nav::test
