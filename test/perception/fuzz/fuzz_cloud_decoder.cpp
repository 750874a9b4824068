// libFuzzer target for the PointCloud2 decoder (built with -fsanitize=fuzzer,address,undefined
// when ORCHARD_NAV_BUILD_FUZZERS=ON and the compiler is clang). The same function is linked
// into test_perception_fuzz_replay, which replays the committed corpus with any compiler.
//
// Beyond "no crash, no out-of-bounds read, no UB", it checks the decoder's contract and
// aborts when it is broken, so a replay run fails loudly.
//
// Run (Debian packages clang and libclang-rt-14-dev), from the repository root:
//   cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
//         -DORCHARD_NAV_BUILD_FUZZERS=ON
//   cmake --build build-fuzz --target fuzz_perception_cloud_decoder
//   mkdir -p /tmp/corpus && cp test/perception/corpus/* /tmp/corpus/
//   build-fuzz/test/perception/fuzz_perception_cloud_decoder -max_total_time=180
//         -max_len=4096 /tmp/corpus
// then keep only the inputs that add coverage:
//   build-fuzz/test/perception/fuzz_perception_cloud_decoder -merge=1 test/perception/corpus
//         /tmp/corpus
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "cloud_fuzz_input.hpp"
#include "orchard_nav/perception/cloud_decoder.hpp"

namespace {

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "decoder contract violated: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  using namespace orchard_nav::perception;
  const orchard_nav::PointCloudData cloud = fuzz::parseFuzzInput(bytes, size);
  DecodeLimits limits;
  limits.max_points = 1U << 20;  // keeps each run fast; the logic does not depend on it
  const DecodeResult result = decodeXyz(cloud, limits);

  std::string message;
  check(validateLayout(cloud, limits, &message) == result.error,
        "validateLayout disagrees with decodeXyz");
  if (result.ok()) {
    const std::uint64_t total = static_cast<std::uint64_t>(cloud.width) * cloud.height;
    check(result.points.size() + result.non_finite == total, "points + non_finite != w*h");
    for (const Point3f& p : result.points) {
      check(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "non-finite point");
    }
  } else {
    check(result.points.empty(), "points returned with an error");
    check(!result.message.empty(), "error without a message");
  }
  return 0;
}
