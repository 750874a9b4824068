#!/usr/bin/env bash
# Builds the core, ROS-layer and component tests (and the node executables they start) once
# with ThreadSanitizer into build-tsan and once with AddressSanitizer + UndefinedBehaviorSanitizer
# into build-asan, and runs those tests under CTest; any report fails the run (halt_on_error,
# -fno-sanitize-recover). Fast DDS, PCL and the other Debian libraries are not instrumented:
# TSan still sees their locks (it intercepts pthread), ASan their heap (it intercepts malloc).
# Usage: scripts/sanitizers.sh [tsan] [asan]   (default: both). .ci/run calls it after the tests.
# Environment: JOBS; SANITIZER_PARTS overrides the parts (e.g. "geometry;controller" for a quick
# check of the core alone).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-$(nproc)}
# Parts with the core libraries, the ROS layer, the components and the node executables; the
# DDS multi-node reliability, bridge and interop suites are left to the ordinary build.
parts=${SANITIZER_PARTS:-"geometry;parameters;controller;planner;perception;sim;evaluation;msgs;ros;components;apps"}
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

run() {
  local name=$1 flags=$2
  local dir=build-$name start=$SECONDS
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
    -DORCHARD_NAV_PARTS="$parts" -DORCHARD_NAV_BUILD_BENCHMARKS=OFF \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" >/dev/null
  cmake --build "$dir" -j "$jobs"
  local built=$SECONDS
  ctest --test-dir "$dir" --output-on-failure --timeout 600
  echo "sanitizers.sh: $name built in $((built - start)) s, tested in $((SECONDS - built)) s"
}

export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 history_size=4"
export ASAN_OPTIONS="halt_on_error=1 detect_leaks=1 detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1 print_stacktrace=1"
common="-g -fno-omit-frame-pointer"
for which in "${@:-tsan asan}"; do
  for one in $which; do
    case $one in
      tsan) run tsan "$common -fsanitize=thread" ;;
      asan) run asan "$common -fsanitize=address,undefined -fno-sanitize-recover=undefined" ;;
      *) echo "usage: $0 [tsan] [asan]" >&2; exit 2 ;;
    esac
  done
done
