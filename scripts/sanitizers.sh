#!/usr/bin/env bash
# Builds the core, ROS-layer and component tests (and the node executables they start) once
# with ThreadSanitizer into build-tsan and once with AddressSanitizer + UndefinedBehaviorSanitizer
# into build-asan, and runs those tests under CTest; any report fails the run (halt_on_error,
# -fno-sanitize-recover). Fast DDS, PCL and the other Debian libraries are not instrumented:
# TSan still sees their locks (it intercepts pthread), ASan their heap (it intercepts malloc).
#
# The generated message code (orchard_nav_msgs, fastddsgen's CDR serialisation) is compiled
# uninstrumented too, at -O1 without debug information (ORCHARD_NAV_GENERATED_CODE_OPTIONS): it
# is plain code called from our instrumented code and calling the uninstrumented Fast CDR, i.e.
# it sits on the Debian side of the line, yet under TSan its 118 translation units took most of
# the build (docs/reliability.md section 7 has the figures). What is lost is a report inside a
# generated serialise/deserialise body; what is kept: every access our code makes to a message,
# the heap checks (ASan intercepts new/delete whoever calls them) and the pthread synchronisation
# that TSan needs to order the threads.
#
# Suppressions (scripts/sanitizer_suppressions/*.supp) name frames inside Debian libraries only,
# each with its reason; a report in our code is fixed, never suppressed.
# Usage: scripts/sanitizers.sh [tsan] [asan]   (default: both). .ci/run calls it after the tests.
# Environment: JOBS; SANITIZER_PARTS overrides the parts (e.g. "geometry;controller" for a quick
# check of the core alone); SANITIZER_TESTS and SANITIZER_EXCLUDE, CTest -R and -E regular
# expressions, choose the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-$(nproc)}
# Parts with the core libraries, the ROS layer, the components and the node executables; the
# DDS multi-node reliability, bridge and interop suites are left to the ordinary build.
parts=${SANITIZER_PARTS:-"geometry;parameters;controller;planner;perception;sim;evaluation;msgs;ros;components;apps"}
test_filter=()
if [[ -n ${SANITIZER_TESTS:-} ]]; then test_filter+=(-R "$SANITIZER_TESTS"); fi
if [[ -n ${SANITIZER_EXCLUDE:-} ]]; then test_filter+=(-E "$SANITIZER_EXCLUDE"); fi
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
suppressions=$PWD/scripts/sanitizer_suppressions

run() {
  local name=$1 flags=$2
  local dir=build-$name start=$SECONDS
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
    -DORCHARD_NAV_PARTS="$parts" -DORCHARD_NAV_BUILD_BENCHMARKS=OFF \
    -DORCHARD_NAV_GENERATED_CODE_OPTIONS="-fno-sanitize=all;-O1;-g0" \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" >/dev/null
  cmake --build "$dir" -j "$jobs"
  local built=$SECONDS
  # Every process writes its reports to a file of its own (log_path), so a report from a node
  # a test started fails the run too, whether or not that test looks at the node's exit code.
  # A test that fails is run once more, as in test.sh (the multi-process DDS tests run 2-15x
  # slower instrumented and meet their time-outs on a loaded machine now and then); a report
  # from either run stays in the folder and fails the stage.
  local reports=$PWD/$dir/sanitizer-reports status=0
  rm -rf "$reports" && mkdir -p "$reports"
  local log="log_path=$reports/$name"
  TSAN_OPTIONS="$TSAN_OPTIONS $log" ASAN_OPTIONS="$ASAN_OPTIONS $log" UBSAN_OPTIONS="$UBSAN_OPTIONS $log" \
    ctest --test-dir "$dir" --output-on-failure --timeout 600 --repeat until-pass:2 \
      "${test_filter[@]}" || status=$?
  echo "sanitizers.sh: $name built in $((built - start)) s, tested in $((SECONDS - built)) s"
  if compgen -G "$reports/*" >/dev/null; then
    echo "sanitizers.sh: $name reports:" >&2
    for report in "$reports"/*; do echo "== $report" >&2; cat "$report" >&2; done
    status=1
  fi
  return "$status"
}

export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 history_size=4 suppressions=$suppressions/tsan.supp"
export ASAN_OPTIONS="halt_on_error=1 detect_leaks=1 detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$suppressions/lsan.supp"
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
