#!/usr/bin/env bash
# Builds every libFuzzer target of orchard_nav with clang, ASan and UBSan (a separate build dir
# in which every library is instrumented too), runs each for a fixed number of executions over a
# copy of its committed corpus and prints, per target, the executions, the corpus growth and the
# findings (crash, leak, timeout or contract-violation inputs). Exit status 1 if any target
# found something.
#
# Usage: scripts/fuzz.sh [RUNS]
#   RUNS  executions per target (default 100000; libFuzzer -runs=RUNS, -seed=1)
# The committed corpora are only read: the fuzzer works on copies in
# $FUZZ_BUILD_DIR/fuzz-work/<target>/corpus (the committed ones are the seed writers' output,
# kept small for the CTest replay).
# Environment: FUZZ_BUILD_DIR (default build-fuzz), JOBS (default nproc), MAX_TOTAL_TIME per
# target in seconds (default 600, a cap in case RUNS is large).
# Needs the Debian packages clang and libclang-rt-dev (or libclang-rt-14-dev).
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-100000}
case "$runs" in
  ''|*[!0-9]*) echo "usage: scripts/fuzz.sh [RUNS]" >&2; exit 2 ;;
esac
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
jobs=${JOBS:-$(nproc)}
max_time=${MAX_TOTAL_TIME:-600}

# name|corpus directory (committed)|-max_len
targets=(
  "fuzz_reliability_track_controller_conversions|test/reliability/corpus/track_controller_conversions|16384"
  "fuzz_reliability_planner_conversions|test/reliability/corpus/planner_conversions|16384"
  "fuzz_reliability_perception_conversions|test/reliability/corpus/perception_conversions|16384"
  "fuzz_reliability_message_conversions|test/reliability/corpus/message_conversions|4096"
  "fuzz_reliability_parameter_file|test/reliability/corpus/parameter_file|4096"
  "fuzz_perception_cloud_decoder|test/perception/corpus|4096"
)

sanitizers="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all"
mkdir -p "$build_dir"
echo "configuring $build_dir (clang, ASan + UBSan on every library; log: $build_dir/configure.log)"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$sanitizers -fno-omit-frame-pointer" \
  -DCMAKE_CXX_FLAGS="$sanitizers -fno-omit-frame-pointer" \
  -DORCHARD_NAV_BUILD_FUZZERS=ON -DORCHARD_NAV_BUILD_BENCHMARKS=OFF \
  -DORCHARD_NAV_PARTS="geometry;parameters;controller;planner;perception;sim;msgs;ros;components;reliability" \
  > "$build_dir/configure.log"
names=()
for t in "${targets[@]}"; do names+=("${t%%|*}"); done
cmake --build "$build_dir" -j "$jobs" --target "${names[@]}"

work="$build_dir/fuzz-work"
rm -rf "$work"
mkdir -p "$work"
status=0
printf '\n%-46s %12s %8s %8s %9s\n' target executions corpus new findings
for t in "${targets[@]}"; do
  IFS='|' read -r name corpus max_len <<<"$t"
  exe=$(find "$build_dir" -type f -name "$name" -perm -u+x | head -n 1)
  mkdir -p "$work/$name/corpus" "$work/$name/artifacts"
  cp "$corpus"/* "$work/$name/corpus/"
  before=$(find "$work/$name/corpus" -type f | wc -l)
  log="$work/$name/fuzz.log"
  set +e
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$exe" -runs="$runs" -max_total_time="$max_time" -max_len="$max_len" -seed=1 \
    -print_final_stats=1 -artifact_prefix="$work/$name/artifacts/" "$work/$name/corpus" \
    > "$log" 2>&1
  rc=$?
  set -e
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  after=$(find "$work/$name/corpus" -type f | wc -l)
  findings=$(find "$work/$name/artifacts" -type f | wc -l)
  if [ "$rc" -ne 0 ] || [ "$findings" -ne 0 ]; then
    status=1
    [ "$findings" -eq 0 ] && findings="rc=$rc"
  fi
  printf '%-46s %12s %8s %8s %9s\n' "$name" "${executions:-?}" "$before" "$((after - before))" \
    "$findings"
done
echo
echo "logs and findings: $work/<target>/fuzz.log, $work/<target>/artifacts/"
exit "$status"
