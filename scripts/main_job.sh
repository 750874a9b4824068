#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the main job on its embedded default
# (README's first command): the Smooth-Planner field experiment, params/scenarios/
# orchard_avoidance.yaml (10 trials per tracker of the plan, every node a separate process over
# Fast DDS), which prints Table 1 beside Smooth-Planner's values and writes
# out/orchard_avoidance/report.md. About 12 minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
# Only what the main job needs is installed and built (install_deps.sh and build.sh
# --main-job); scripts/test.sh installs and builds the rest in the same build tree.
if [ "$(id -u)" -eq 0 ]; then
  bash scripts/install_deps.sh --main-job
  # The sim's 64 x 2048 clouds over UDP need socket buffers above the kernel default
  # (docker/README.md); without them fragments are dropped and clouds arrive late or never.
  sysctl -q -w net.core.rmem_max=16777216 net.core.wmem_max=16777216 2>/dev/null ||
    echo "main_job.sh: could not raise socket buffer limits (not fatal)"
fi
bash scripts/build.sh --main-job
exec "${BUILD_DIR:-build}/src/apps/orchard_nav" run params/scenarios/orchard_avoidance.yaml \
  --out out/orchard_avoidance
