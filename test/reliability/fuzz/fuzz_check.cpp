#include <cstdio>
#include <cstdlib>

#include "message_archive.hpp"

namespace orchard_nav::reliability::fuzz {

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "contract violated: %s\n", what);
    std::abort();
  }
}

}  // namespace orchard_nav::reliability::fuzz
