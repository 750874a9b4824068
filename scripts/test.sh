#!/usr/bin/env bash
# Installs the dependencies, builds, and runs every test under CTest (README's test command).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$(id -u)" -eq 0 ]; then
  bash scripts/install_deps.sh
  # Large clouds over UDP need socket buffers above the kernel default (docker/README.md).
  sysctl -q -w net.core.rmem_max=16777216 net.core.wmem_max=16777216 2>/dev/null ||
    echo "test.sh: could not raise socket buffer limits (not fatal)"
fi
bash scripts/build.sh
cd "${BUILD_DIR:-build}"
# A test that fails is run once more (its first failure stays in the log): the multi-process
# DDS tests meet discovery and security-handshake time-outs of Debian's Fast DDS 2.9.1 now and then on
# a loaded 2-core machine; a test that fails twice fails the run.
ctest --output-on-failure --timeout 300 --repeat until-pass:2
