#!/usr/bin/env bash
# Tests docker/entrypoint.sh as a script, without docker: fake node executables on PATH record
# their argv, ROS_DOMAIN_ID and PID, and exit with a chosen code. With APPS_DIR (a build's
# src/apps holding orchard_nav_sim), the real sim is also started through the entrypoint and
# must end cleanly (exit 0, its shutdown summary logged) on SIGTERM, as under `docker stop`.
#   entrypoint_test.sh PATH/TO/entrypoint.sh [APPS_DIR]
set -uo pipefail

entrypoint=${1:?usage: entrypoint_test.sh PATH/TO/entrypoint.sh [APPS_DIR]}
apps_dir=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin" "$work/params"

# A fake node: one argument per line in $work/argv, then the environment and its PID; exits
# with $FAKE_EXIT (default 0).
for name in perception planner track_controller sim container; do
  cat >"$work/bin/orchard_nav_${name}" <<EOF
#!/usr/bin/env bash
printf '%s\n' "\$0" "\$@" >"$work/argv"
echo "domain=\${ROS_DOMAIN_ID-unset}" >"$work/env"
echo "\$\$" >"$work/pid"
exit "\${FAKE_EXIT:-0}"
EOF
  chmod +x "$work/bin/orchard_nav_${name}"
done
echo "track_controller: {ros__parameters: {}}" >"$work/params/track_controller.yaml"
echo "planner: {ros__parameters: {}}" >"$work/params/mine.yaml"

failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# run [VAR=value ...] -- ARGS...: runs the entrypoint with a clean ORCHARD_NAV_* environment;
# sets $status, $stderr and $argv (the fake node's argv without $0, space-joined).
run() {
  local env_args=()
  while [ "$1" != "--" ]; do
    env_args+=("$1")
    shift
  done
  shift
  rm -f "$work/argv" "$work/env" "$work/pid"
  env -u ORCHARD_NAV_PARAMS_FILE -u ORCHARD_NAV_ROS_ARGS -u ROS_DOMAIN_ID \
    PATH="$work/bin:$PATH" ORCHARD_NAV_PARAMS_DIR="$work/params" "${env_args[@]}" \
    bash "$entrypoint" "$@" 2>"$work/stderr"
  status=$?
  stderr=$(cat "$work/stderr")
  argv=""
  if [ -f "$work/argv" ]; then argv=$(tail -n +2 "$work/argv" | paste -sd ' ' -); fi
}

expect_argv() {  # expect_argv WHAT EXPECTED
  [ "$status" -eq 0 ] || fail "$1: exit $status ($stderr)"
  [ "$argv" = "$2" ] || fail "$1: argv '$argv', expected '$2'"
}

expect_exit2() {  # expect_exit2 WHAT TEXT_IN_STDERR
  [ "$status" -eq 2 ] || fail "$1: exit $status, expected 2"
  [ ! -f "$work/argv" ] || fail "$1: the node was started"
  [[ "$stderr" == *"$2"* ]] || fail "$1: stderr '$stderr' lacks '$2'"
}

# Default parameter file of the node, when it exists in the params dir.
run -- track_controller
expect_argv "default params file" "--ros-args --params-file $work/params/track_controller.yaml"
[ "$(head -1 "$work/argv")" = "$work/bin/orchard_nav_track_controller" ] ||
  fail "short name: ran $(head -1 "$work/argv")"

# The full executable name is accepted too; no default file for planner in this params dir.
run -- orchard_nav_planner
expect_argv "full name, no default file" "--ros-args"

# Explicit file, environment --ros-args, then the container's arguments last.
run ORCHARD_NAV_PARAMS_FILE="$work/params/mine.yaml" \
  ORCHARD_NAV_ROS_ARGS="-r /odom:=/state  -p use_sim_time:=true" ROS_DOMAIN_ID=42 -- \
  planner --ros-args -p "goal tolerance:=1" -r __ns:=/robot1
expect_argv "env and container args" \
  "--ros-args --params-file $work/params/mine.yaml -r /odom:=/state -p use_sim_time:=true --ros-args -p goal tolerance:=1 -r __ns:=/robot1"
grep -qx "domain=42" "$work/env" || fail "ROS_DOMAIN_ID not passed: $(cat "$work/env")"
# The argument with a space stays one argument.
grep -qx "goal tolerance:=1" "$work/argv" || fail "an argument with a space was split"

# Arguments before --ros-args stay in front (orchard_nav_container --nodes ...); the container
# gets no default parameter file.
run ORCHARD_NAV_ROS_ARGS="-p a:=1" -- container --nodes planner,track_controller
expect_argv "container" "--nodes planner,track_controller --ros-args -p a:=1"

# An empty ORCHARD_NAV_PARAMS_FILE means no parameter file at all.
run ORCHARD_NAV_PARAMS_FILE= -- track_controller
expect_argv "empty params file" "--ros-args"

# Unset ROS_DOMAIN_ID is domain 0, passed on explicitly; a leading zero is decimal.
run -- sim
grep -qx "domain=0" "$work/env" || fail "unset ROS_DOMAIN_ID: $(cat "$work/env")"
run ROS_DOMAIN_ID=010 -- sim
grep -qx "domain=10" "$work/env" || fail "ROS_DOMAIN_ID=010: $(cat "$work/env")"

# Errors: exit 2 with a clear message, and the node is never started.
run -- navigator
expect_exit2 "unknown node" "unknown node 'navigator'"
run --
expect_exit2 "no node" "usage"
run ROS_DOMAIN_ID=233 -- planner
expect_exit2 "domain too large" "ROS_DOMAIN_ID='233'"
run ROS_DOMAIN_ID=abc -- planner
expect_exit2 "domain not a number" "ROS_DOMAIN_ID='abc'"
run ORCHARD_NAV_PARAMS_FILE=/nonexistent/planner.yaml -- planner
expect_exit2 "missing params file" "/nonexistent/planner.yaml"
run PATH=/usr/bin:/bin -- planner
expect_exit2 "node not installed" "'orchard_nav_planner' is not on PATH"

# The node's exit code is the container's.
run FAKE_EXIT=3 -- planner
[ "$status" -eq 3 ] || fail "node exit code 3 became $status"

# exec: the node replaces the entrypoint (same PID), so docker's SIGTERM reaches the node.
rm -f "$work/pid"
PATH="$work/bin:$PATH" ORCHARD_NAV_PARAMS_DIR="$work/params" bash "$entrypoint" planner &
launched=$!
wait "$launched"
[ "$(cat "$work/pid" 2>/dev/null)" = "$launched" ] ||
  fail "the node ran as PID $(cat "$work/pid" 2>/dev/null), not as the entrypoint's $launched"

# The real node through the entrypoint: SIGTERM to the entrypoint's PID is handled by the node.
if [ -n "$apps_dir" ] && [ -x "$apps_dir/orchard_nav_sim" ]; then
  PATH="$apps_dir:$PATH" ORCHARD_NAV_PARAMS_FILE='' ROS_DOMAIN_ID=$((($$ % 200) + 10)) \
    ORCHARD_NAV_ROS_ARGS="-p lidar_enabled:=false" bash "$entrypoint" sim >"$work/sim.log" 2>&1 &
  sim_pid=$!
  for _ in $(seq 100); do
    grep -q "world" "$work/sim.log" && break
    sleep 0.1
  done
  kill -TERM "$sim_pid"
  wait "$sim_pid"
  sim_status=$?
  [ "$sim_status" -eq 0 ] || fail "orchard_nav_sim exited $sim_status on SIGTERM: $(cat "$work/sim.log")"
  grep -q "stopping at sim time" "$work/sim.log" || fail "the sim did not shut down cleanly"
  echo "real node: orchard_nav_sim ended cleanly on SIGTERM"
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "entrypoint: all checks passed"
