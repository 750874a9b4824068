#!/usr/bin/env bash
# Runs shellcheck on every shell script of the project: scripts/*.sh, docker/*.sh, .ci/run and the
# test scripts of test/interop and test/ros. Exit 77 (CTest: skipped) when shellcheck is not installed.
# Usage: shellcheck_test.sh REPO_ROOT
set -uo pipefail
root=${1:?usage: shellcheck_test.sh REPO_ROOT}
if ! command -v shellcheck >/dev/null 2>&1; then
  echo "shellcheck is not installed (apt-get install shellcheck): skipped"
  exit 77
fi
shopt -s nullglob
files=("$root"/scripts/*.sh "$root"/docker/*.sh "$root"/.ci/run "$root"/test/interop/*.sh "$root"/test/ros/*.sh)
echo "shellcheck $(shellcheck --version | sed -n 's/^version: //p') on ${#files[@]} files"
shellcheck --shell=bash "${files[@]}"
