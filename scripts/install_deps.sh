#!/usr/bin/env bash
# Installs every Debian package that orchard_nav's build, tests and reports need.
# Used by README.md, .ci/run and docker/Dockerfile. Safe to run more than once.
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then
  echo "install_deps.sh: run as root (it calls apt-get)" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive

packages=(
  # toolchain
  build-essential cmake git pkg-config ninja-build clang-format
  # middleware: Fast DDS 2.9.1 and its IDL code generator
  libfastrtps-dev libfastcdr-dev fastddsgen
  # algorithms
  libeigen3-dev libpcl-dev liboctomap-dev libyaml-cpp-dev liblbfgspp-dev libnanoflann-dev
  nlohmann-json3-dev libcli11-dev libssl-dev zlib1g-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # a second DDS vendor for interoperability tests
  cyclonedds-dev cyclonedds-tools
  # reports: plots
  gnuplot-nox
  # operator HMI bridge (Foxglove WebSocket protocol) and its headless-browser test
  libwebsocketpp-dev libasio-dev chromium
  # fuzz targets (libFuzzer with ASan/UBSan)
  clang
  # the MCAP reader test runs the official @mcap/core reader (npm, added below)
  nodejs
  # process tools used by the scripts
  procps
  # scripts/make_keystore.sh (SROS2 keystores: certificates, S/MIME signing, the policy file)
  openssl libxml2-utils
  # checks of the deployment files (test/interop): shell scripts and the compose file
  shellcheck docker-compose
)

apt-get update
apt-get install -y --no-install-recommends "${packages[@]}"
# Debian packages npm separately from nodejs; a nodejs build that bundles npm conflicts with it.
if ! command -v npm >/dev/null 2>&1; then
  apt-get install -y --no-install-recommends npm
fi
