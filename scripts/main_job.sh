#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the main job on its embedded default
# (README's first command).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$(id -u)" -eq 0 ]; then
  bash scripts/install_deps.sh
fi
bash scripts/build.sh
exec "${BUILD_DIR:-build}/src/apps/orchard_nav" demo
