#!/usr/bin/env bash
# Builds and runs a soak program (docs/reliability.md section 4), then prints its figures.
#
#   scripts/soak.sh [DURATION] [orchard_nav_soak options, e.g. --csv rss.csv]
#     Open loop (orchard_nav_soak): 10 Hz 64 x 2048 clouds played by the soak program through
#     perception -> planner -> track_controller for DURATION seconds (default 600); resident
#     memory over time and its growth, dropped clouds, latency per stage, unplanned stops.
#   scripts/soak.sh --closed-loop [DURATION] [orchard_nav_closed_loop_soak options]
#     Closed loop (orchard_nav_closed_loop_soak): the sim with its LiDAR, perception, planner and
#     track_controller drive the avoidance scenario's half-loop trials back to back for DURATION
#     seconds (default 1800); also writes OUT/rss.csv and OUT/rss.png (RSS per process over time)
#     and the node logs to OUT (default /tmp/orchard_nav_closed_loop_soak, env SOAK_OUT).
#
# Environment: BUILD_DIR (default build), JOBS, ROS_DOMAIN_ID (default 77, away from 0; the
# program locks it for the run, as test leases do, and stops at once if a test or another soak
# holds it).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
closed_loop=false
if [ "${1:-}" = "--closed-loop" ]; then
  closed_loop=true
  shift
fi
if $closed_loop; then default_duration=1800; else default_duration=600; fi
duration=${1:-$default_duration}
[ $# -gt 0 ] && shift
target=$($closed_loop && echo orchard_nav_closed_loop_soak || echo orchard_nav_soak)
cmake --build "$build_dir" --target "$target" -j "${JOBS:-2}" > /dev/null
for buffer in rmem_max wmem_max; do
  if [ "$(cat /proc/sys/net/core/$buffer)" -lt 16777216 ]; then
    echo "warning: net.core.$buffer < 16 MB: 6 MB clouds over UDP will be dropped" \
         "(sysctl -w net.core.rmem_max=16777216 net.core.wmem_max=16777216)" >&2
  fi
done
export ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-77}
if $closed_loop; then
  warmup=120
  if [ "$duration" -lt 480 ]; then warmup=$((duration / 4)); fi
  out=${SOAK_OUT:-/tmp/orchard_nav_closed_loop_soak}
  mkdir -p "$out"
  exec "$build_dir/src/reliability/orchard_nav_closed_loop_soak" --duration "$duration" \
    --warmup "$warmup" --sample-period 10 --log-dir "$out" --csv "$out/rss.csv" \
    --plot "$out/rss.png" "$@"
fi
warmup=30
if [ "$duration" -lt 120 ]; then warmup=$((duration / 4)); fi
exec "$build_dir/src/reliability/orchard_nav_soak" --duration "$duration" --warmup "$warmup" \
  --sample-period "$([ "$duration" -ge 600 ] && echo 30 || echo 5)" "$@"
