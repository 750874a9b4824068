#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the main job on its embedded default
# (README's first command): the Smooth-Planner field experiment, params/scenarios/
# orchard_avoidance.yaml (10 trials, every node a separate process over Fast DDS), which prints
# Table 1 beside Smooth-Planner's values and writes out/orchard_avoidance/report.md. About 6 minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$(id -u)" -eq 0 ]; then
  bash scripts/install_deps.sh
fi
bash scripts/build.sh
exec "${BUILD_DIR:-build}/src/apps/orchard_nav" run params/scenarios/orchard_avoidance.yaml \
  --out out/orchard_avoidance
