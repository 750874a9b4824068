#!/usr/bin/env bash
# Builds and runs the soak test (orchard_nav_soak, docs/reliability.md): 10 Hz 64 x 2048 clouds
# through perception -> planner -> track_controller for DURATION seconds (default 600), then
# prints resident memory over time and its growth, dropped clouds and latency per stage.
# Usage: scripts/soak.sh [DURATION] [orchard_nav_soak options, e.g. --csv rss.csv]
# Environment: BUILD_DIR (default build), JOBS, ROS_DOMAIN_ID (default 77, away from 0).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
duration=${1:-600}
[ $# -gt 0 ] && shift
cmake --build "$build_dir" --target orchard_nav_soak -j "${JOBS:-$(nproc)}" > /dev/null
for buffer in rmem_max wmem_max; do
  if [ "$(cat /proc/sys/net/core/$buffer)" -lt 16777216 ]; then
    echo "warning: net.core.$buffer < 16 MB: 6 MB clouds over UDP will be dropped" \
         "(sysctl -w net.core.rmem_max=16777216 net.core.wmem_max=16777216)" >&2
  fi
done
warmup=30
if [ "$duration" -lt 120 ]; then warmup=$((duration / 4)); fi
export ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-77}
exec "$build_dir/src/reliability/orchard_nav_soak" --duration "$duration" --warmup "$warmup" \
  --sample-period "$([ "$duration" -ge 600 ] && echo 30 || echo 5)" "$@"
