#!/usr/bin/env bash
# Installs every Debian package that orchard_nav's build, tests and reports need.
# Used by README.md, .ci/run and docker/Dockerfile. Safe to run more than once.
#
#   install_deps.sh             everything (README's test command, CI, the docker build stage)
#   install_deps.sh --main-job  only what the main job builds and runs (scripts/main_job.sh):
#                               no test frameworks, second DDS vendor, browser, fuzzing compiler,
#                               Node.js or deployment checkers
set -euo pipefail

main_job_only=false
case "${1:-}" in
  "") ;;
  --main-job) main_job_only=true ;;
  *)
    echo "install_deps.sh: unknown argument '$1' (expected nothing or --main-job)" >&2
    exit 2
    ;;
esac

if [ "$(id -u)" -ne 0 ]; then
  echo "install_deps.sh: run as root (it calls apt-get)" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive

# What the main job needs: build the nodes and the CLI, run the scenario, draw the plots.
main_job_packages=(
  # toolchain
  build-essential cmake git pkg-config ninja-build
  # middleware: Fast DDS 2.9.1 and its IDL code generator
  libfastrtps-dev libfastcdr-dev fastddsgen
  # algorithms
  libeigen3-dev libpcl-dev liboctomap-dev libyaml-cpp-dev liblbfgspp-dev libnanoflann-dev
  nlohmann-json3-dev libcli11-dev libssl-dev zlib1g-dev
  # reports: plots
  gnuplot-nox
  # process tools used by the scripts
  procps
)

# Everything: the main job's packages and those of the tests, fuzzing, benchmarks,
# interoperability and deployment checks and the bridge.
packages=(
  "${main_job_packages[@]}"
  clang-format
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # a second DDS vendor for interoperability tests
  cyclonedds-dev cyclonedds-tools
  # discovery tests: Fast DDS Discovery Server (fastdds discovery), network namespaces (ip netns)
  fastdds-tools iproute2
  # operator HMI bridge (Foxglove WebSocket protocol) and its headless-browser test
  libwebsocketpp-dev libasio-dev chromium
  # fuzz targets (libFuzzer with ASan/UBSan)
  clang
  # the MCAP reader test runs the official @mcap/core reader (npm, added below)
  nodejs
  # scripts/make_keystore.sh (SROS2 keystores: certificates, S/MIME signing, the policy file)
  openssl libxml2-utils
  # checks of the deployment files (test/interop): shell scripts and the compose file
  shellcheck docker-compose
)

apt-get update
if "$main_job_only"; then
  apt-get install -y --no-install-recommends "${main_job_packages[@]}"
  exit 0
fi
apt-get install -y --no-install-recommends "${packages[@]}"
# Debian packages npm separately from nodejs; a nodejs build that bundles npm conflicts with it.
if ! command -v npm >/dev/null 2>&1; then
  apt-get install -y --no-install-recommends npm
fi
