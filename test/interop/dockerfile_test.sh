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
  grep -Eq "$1" "$dockerfile" || fail "Dockerfile: $2"
}

[ -f "$dockerfile" ] || { echo "FAIL: no $dockerfile" >&2; exit 1; }
[ "$(grep -Ec '^FROM debian:bookworm( |$)' "$dockerfile")" -eq 2 ] ||
  fail "Dockerfile: expected two stages FROM debian:bookworm"
has '^RUN bash scripts/install_deps\.sh$' "the build stage must run scripts/install_deps.sh"
has '^RUN .*bash scripts/build\.sh$' "the build stage must run scripts/build.sh"
has '^USER orchard$' "the runtime stage must switch to the non-root user orchard"
has 'useradd ' "the runtime stage must create a user"
has 'nologin orchard$' "the user must be orchard, without a login shell"
has '^ENTRYPOINT \["/opt/orchard_nav/bin/entrypoint\.sh"\]$' "ENTRYPOINT must be the entrypoint"
# .ci/run and README use the same scripts: if they were renamed, the Dockerfile must follow.
grep -q 'scripts/test.sh' "$root/.ci/run" || fail ".ci/run no longer runs scripts/test.sh"
grep -q 'install_deps.sh' "$root/scripts/test.sh" || fail "scripts/test.sh no longer installs deps"

# Every node executable (src/apps/<name>_main.cpp → orchard_nav_<name>, except the CLI).
for source in "$root"/src/apps/*_main.cpp; do
  name=$(basename "$source" _main.cpp)
  [ "$name" = cli ] && continue
  grep -q "/build/src/apps/orchard_nav_${name}\b" "$dockerfile" ||
    fail "Dockerfile does not copy orchard_nav_${name}"
done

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
