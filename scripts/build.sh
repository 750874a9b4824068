#!/usr/bin/env bash
# Configures and builds orchard_nav (Release) into ${BUILD_DIR:-build}, with Ninja when it is
# installed (a build tree keeps the generator it was first configured with).
#
#   build.sh             everything: libraries, executables, tests, fuzz targets, benchmarks
#                        (README's test command)
#   build.sh --main-job  only what the main job runs: the sim, perception, planner and
#                        track_controller executables and the orchard_nav CLI (README's main
#                        command); no test framework, bridge or benchmark is configured
#
# The same build tree serves both: each mode sets every option it depends on.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}

main_job_only=false
case "${1:-}" in
  "") ;;
  --main-job) main_job_only=true ;;
  *)
    echo "build.sh: unknown argument '$1' (expected nothing or --main-job)" >&2
    exit 2
    ;;
esac

generator=()
if [ ! -f "$build_dir/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then
  generator=(-G Ninja)
fi

if "$main_job_only"; then
  # The parts the node executables and the CLI are built from (CMakeLists.txt).
  cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DORCHARD_NAV_BUILD_TESTS=OFF -DORCHARD_NAV_BUILD_BENCHMARKS=OFF \
    "-DORCHARD_NAV_PARTS=geometry;parameters;controller;planner;perception;sim;evaluation;mcap;msgs;ros;components;runner;apps"
  cmake --build "$build_dir" -j "$jobs" --target orchard_nav orchard_nav_sim_node \
    orchard_nav_perception_node orchard_nav_planner_node orchard_nav_track_controller
else
  cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DORCHARD_NAV_BUILD_TESTS=ON -DORCHARD_NAV_BUILD_BENCHMARKS=ON -DORCHARD_NAV_PARTS=
  cmake --build "$build_dir" -j "$jobs"
fi
