#!/usr/bin/env bash
# Checks the deployment files without a Docker engine: installs Debian's docker-compose
# and shellcheck (as root), then runs the compose, Dockerfile, entrypoint and shellcheck checks of
# test/interop/ (the same scripts CTest runs). An optional APPS_DIR (a build's src/apps) also
# checks that the runtime image installs every library the built node executables link.
#   bash scripts/check_deployment_files.sh [APPS_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$(id -u)" -eq 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  if ! command -v docker-compose >/dev/null 2>&1 || ! command -v shellcheck >/dev/null 2>&1; then
    apt-get update
    apt-get install -y --no-install-recommends docker-compose shellcheck
  fi
fi
bash test/interop/compose_test.sh .
bash test/interop/dockerfile_test.sh . "${1:-}"
bash test/interop/entrypoint_test.sh docker/entrypoint.sh
bash test/interop/shellcheck_test.sh .
