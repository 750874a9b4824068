#!/usr/bin/env bash
# Checks docker/Dockerfile without a Docker engine:
#   - both stages are debian:bookworm; the build stage runs the same install and build scripts
#     as README.md and .ci/run; the runtime stage runs as a non-root user through the entrypoint;
#   - every node executable of src/apps is copied into the image;
#   - with APPS_DIR (a build's src/apps), every shared library the built executables there link
#     comes from a Debian package the runtime stage installs (or from the base image).
#   dockerfile_test.sh REPO_ROOT [APPS_DIR]
set -uo pipefail

root=${1:?usage: dockerfile_test.sh REPO_ROOT [APPS_DIR]}
apps_dir=${2:-}
dockerfile=$root/docker/Dockerfile
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
has() {  # has REGEX WHAT
  grep -Eq -e "$1" "$dockerfile" || fail "Dockerfile: $2"
}

[ -f "$dockerfile" ] || { echo "FAIL: no $dockerfile" >&2; exit 1; }
[ "$(grep -Ec '^FROM debian:bookworm( |$)' "$dockerfile")" -eq 2 ] ||
  fail "Dockerfile: expected two stages FROM debian:bookworm"
build_stage=$(sed -n '/^FROM debian:bookworm AS build/,/^FROM debian:bookworm AS runtime/p' "$dockerfile")
has '^USER orchard$' "the runtime stage must switch to the non-root user orchard"
has 'useradd ' "the runtime stage must create a user"
has 'nologin orchard$' "the user must be orchard, without a login shell"
has '^ENTRYPOINT \["/opt/orchard_nav/bin/entrypoint\.sh"\]$' "ENTRYPOINT must be the entrypoint"
has '^  CMD \["/opt/orchard_nav/bin/healthcheck\.sh"\]$' "HEALTHCHECK must run docker/healthcheck.sh"
grep -q '^HEALTHCHECK ' "$dockerfile" || fail "Dockerfile: no HEALTHCHECK"
# The build stage builds the nodes only: no tests, benchmarks or fuzzers.
has '-DORCHARD_NAV_BUILD_TESTS=OFF' "the build stage must not build the tests"
has '-DORCHARD_NAV_BUILD_BENCHMARKS=OFF' "the build stage must not build the benchmarks"
grep -v '^#' <<<"$build_stage" | grep -qi 'fuzz' &&
  fail "Dockerfile: the build stage must not build fuzzers"
# Each package the build stage installs is one of scripts/install_deps.sh (the list README and
# CI install), so the image cannot drift onto packages the project does not declare.
build_packages=$(sed -n '/apt-get install/,/rm -rf/p' <<<"$build_stage" | sed 's/[\]//g' |
  tr -s ' ' '\n' | grep -E '^[a-z0-9][a-z0-9.+-]+$' | grep -vxE 'apt-get|install|rm')
# (both of its lists: the main job's packages and everything else)
declared=$(sed -n '/^\(main_job_\)\{0,1\}packages=(/,/^)/p' "$root/scripts/install_deps.sh" |
  grep -v '^ *#' | tr -s ' ()' '\n')
[ -n "$build_packages" ] || fail "Dockerfile: the build stage installs no packages"
for package in $build_packages; do
  grep -qx "$package" <<<"$declared" || fail "Dockerfile installs $package, which scripts/install_deps.sh does not"
done
# .ci/run runs the tests, then builds and runs the images (scripts/docker_check.sh).
grep -q 'scripts/test.sh' "$root/.ci/run" || fail ".ci/run no longer runs scripts/test.sh"
grep -q 'scripts/docker_check.sh' "$root/.ci/run" || fail ".ci/run does not run scripts/docker_check.sh"

# Every node executable (src/apps/<name>_main.cpp → orchard_nav_<name>, except the CLI) is
# built by the build stage (target orchard_nav_<name>, or orchard_nav_<name>_node where a core
# library has that name: src/apps/CMakeLists.txt) and copied.
for source in "$root"/src/apps/*_main.cpp; do
  name=$(basename "$source" _main.cpp)
  [ "$name" = cli ] && continue
  grep -Eq "[[:space:]]orchard_nav_${name}(_node)?([[:space:]]|$)" <<<"$build_stage" ||
    fail "the build stage does not build orchard_nav_${name}"
  grep -q "/build/src/apps/orchard_nav_${name}\b" "$dockerfile" ||
    fail "Dockerfile does not copy orchard_nav_${name}"
done
grep -Eq '[[:space:]]orchard_nav_bridge([[:space:]]|$)' <<<"$build_stage" ||
  fail "the build stage does not build orchard_nav_bridge"

# The HMI bridge (src/bridge) and the mission page it serves from <bin>/../share.
has '/build/src/bridge/orchard_nav_bridge' "the Dockerfile must copy orchard_nav_bridge"
has '^COPY web/mission/ /opt/orchard_nav/share/orchard_nav/web/mission/$' \
  "the Dockerfile must copy web/mission/ where the bridge looks for it"

# Libraries → packages, on the executables that were built here.
if [ -n "$apps_dir" ]; then
  installed=$(sed -n '/^FROM debian:bookworm AS runtime/,$p' "$dockerfile" |
    sed -n '/apt-get install/,/rm -rf/p' | sed 's/[\]//g' | tr -s ' ' '\n' | grep -E '^lib[a-z0-9.+-]+$')
  base="libc6 libgcc-s1 zlib1g"
  checked=0
  for exe in "$apps_dir"/orchard_nav_*; do
    if [ ! -f "$exe" ] || [ ! -x "$exe" ]; then continue; fi
    [ "$(basename "$exe")" = orchard_nav ] && continue
    checked=$((checked + 1))
    for lib in $(ldd "$exe" | awk '$3 ~ /^\// {print $3}'); do
      real=$(readlink -f "$lib")
      package=$(dpkg -S "$real" 2>/dev/null || dpkg -S "/usr${real#/usr}" 2>/dev/null ||
        dpkg -S "${real#/usr}" 2>/dev/null)
      package=${package%%:*}
      [ -n "$package" ] || { fail "$(basename "$exe"): $lib belongs to no Debian package"; continue; }
      if ! grep -qx "$package" <<<"$installed" && [[ " $base " != *" $package "* ]]; then
        fail "$(basename "$exe") links $lib from $package, which the runtime stage does not install"
      fi
    done
  done
  echo "checked the libraries of $checked executable(s) in $apps_dir"
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "Dockerfile: all checks passed"
