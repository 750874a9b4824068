#!/usr/bin/env bash
# Builds orchard_nav's image and runs the stack in docker on this machine (docker/README.md,
# "The docker check"). As root:
#   bash scripts/docker_check.sh [BUILD_DIR]
# BUILD_DIR (default: build, as scripts/test.sh makes it) is a build of this checkout with the
# tests; the host-side check program and the Cyclone DDS controller of test/interop come from it
# (built there when missing).
#
#  1. Engine: installs docker.io, debootstrap and docker-compose when missing, starts dockerd
#     when it is not running (and stops only a dockerd it started), makes the base image
#     debian:bookworm with debootstrap from the mirror of this machine's apt sources when it is
#     missing.
#  2. Images: docker/Dockerfile (orchard_nav:check) and docker/foreign_controller.Dockerfile;
#     prints build times and sizes. Re-running reuses the base image and the build cache.
#  3. Stack: docker-compose (docker/compose.yaml, profile demo) brings up sim, perception,
#     planner and track_controller; every container must report healthy; the sim runs the world
#     of params/scenarios/orchard_avoidance.yaml and, from the host, the robot must go around the
#     box to the goal 20 m down the alley without a collision.
#  4. HMI: the bridge (profile hmi) serves the mission page and accepts a Foxglove WebSocket
#     handshake from the host.
#  5. Planner fault: the planner's process killed (SIGKILL) during a run -> a zero Twist on
#     /cmd_vel, the restart policy brings the planner back and the run completes.
#  6. Controller stop and node swap: docker stop of the track_controller during a run -> a zero
#     Twist on the wire before the container has exited; the Cyclone DDS controller in its own
#     image then drives the robot; then ours again, to the goal.
# Fails with a message at the first step that fails (never passes when the engine is missing);
# removes every container and network it made, also on failure.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build_dir=$(realpath -m "${1:-${BUILD_DIR:-build}}")
project=orchard_nav_check
image=orchard_nav:check
foreign_image=orchard_nav_foreign_controller:check
foreign_name=${project}_foreign_controller
work=$(mktemp -d /tmp/orchard_nav_docker_check.XXXXXX)
t0=$SECONDS
started_dockerd=""
compose_up=""
failed=1

say() { printf 'docker_check [%4ds] %s\n' "$((SECONDS - t0))" "$*"; }
die() {
  printf 'docker_check [%4ds] FAIL: %s\n' "$((SECONDS - t0))" "$*" >&2
  exit 1
}

if [ "$(id -u)" -ne 0 ]; then
  die "run as root (it installs packages, starts dockerd and runs containers)"
fi

# --- 1. Engine -------------------------------------------------------------------------------
missing=()
command -v dockerd >/dev/null 2>&1 || missing+=(docker.io)
command -v debootstrap >/dev/null 2>&1 || missing+=(debootstrap)
command -v docker-compose >/dev/null 2>&1 || missing+=(docker-compose)
if [ "${#missing[@]}" -gt 0 ]; then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  { apt-get update && apt-get install -y --no-install-recommends "${missing[@]}"; } \
    >"$work/apt.log" 2>&1 || { tail -20 "$work/apt.log"; die "cannot install ${missing[*]}"; }
fi
# docker.io's own client (/usr/bin/docker) speaks the daemon's API version; another client
# earlier on PATH may not.
docker_bin=/usr/bin/docker
[ -x "$docker_bin" ] || docker_bin=$(command -v docker) || die "no docker client after install"
dk() { "$docker_bin" "$@"; }
compose() {
  docker-compose -p "$project" -f "$root/docker/compose.yaml" --profile demo --profile hmi "$@"
}

dump_logs() {
  local id
  for id in $(dk ps -aq --filter "label=com.docker.compose.project=$project") \
    $(dk ps -aq --filter "name=^${foreign_name}$"); do
    echo "----- $(dk inspect -f '{{.Name}} {{.State.Status}} exit={{.State.ExitCode}} restarts={{.RestartCount}}' "$id") (last 40 lines)"
    dk logs --tail 40 "$id" 2>&1 || true
  done
  for f in "$work"/run*.log; do
    [ -f "$f" ] && { echo "----- $(basename "$f") (last 20 lines)"; tail -20 "$f"; }
  done
}

cleanup() {
  local status=$?
  trap - EXIT INT TERM
  if [ -n "$compose_up" ]; then
    [ "$failed" -eq 0 ] || dump_logs
    dk rm -f "$foreign_name" >/dev/null 2>&1 || true
    compose down --remove-orphans -t 10 >"$work/down.log" 2>&1 || cat "$work/down.log"
  fi
  jobs -p | xargs -r kill 2>/dev/null || true
  if [ -n "$started_dockerd" ]; then
    say "stopping the dockerd this check started (pid $started_dockerd)"
    kill -TERM "$started_dockerd" 2>/dev/null || true
    for _ in $(seq 30); do kill -0 "$started_dockerd" 2>/dev/null || break; sleep 1; done
  fi
  rm -rf "$work"
  if [ "$failed" -ne 0 ]; then
    echo "docker_check: FAILED after $((SECONDS - t0)) s" >&2
    [ "$status" -ne 0 ] || status=1
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

if ! dk info >/dev/null 2>&1; then
  say "starting dockerd"
  dockerd >"$work/dockerd.log" 2>&1 &
  started_dockerd=$!
  for _ in $(seq 90); do
    dk info >/dev/null 2>&1 && break
    kill -0 "$started_dockerd" 2>/dev/null || break
    sleep 1
  done
  if ! dk info >/dev/null 2>&1; then
    tail -30 "$work/dockerd.log" >&2
    die "the Docker engine did not start (dockerd's log above): docker cannot run on this machine"
  fi
fi
say "engine: $(dk info --format 'docker {{.ServerVersion}}, storage {{.Driver}}, cgroup {{.CgroupVersion}}')"

# The first bookworm "deb" mirror of the machine's apt sources (deb822 or one-line format).
apt_mirror() {
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk 'BEGIN { RS = ""; FS = "\n" }
      { uri = ""; deb = 0; suite = 0; off = 0
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^[ \t]*#/) continue
          key = $i; sub(/:.*/, "", key); value = $i; sub(/^[^:]*:[ \t]*/, "", value)
          if (key == "Types" && value ~ /(^|[ \t])deb([ \t]|$)/) deb = 1
          if (key == "Suites" && value ~ /(^|[ \t])bookworm([ \t]|$)/) suite = 1
          if (key == "Enabled" && value ~ /^no/) off = 1
          if (key == "URIs") { split(value, u, /[ \t]+/); uri = u[1] }
        }
        if (deb && suite && !off && uri != "") { print uri; exit } }' "$f"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    sed -E 's/\[[^]]*\]//' "$f" | awk '$1 == "deb" && $3 == "bookworm" { print $2; exit }'
  done
}

if ! dk image inspect debian:bookworm >/dev/null 2>&1; then
  mirror=$(apt_mirror | head -1)
  [ -n "$mirror" ] || die "no bookworm mirror in /etc/apt/sources.list(.d): cannot debootstrap"
  say "making the base image debian:bookworm (debootstrap minbase from $mirror)"
  base_start=$SECONDS
  debootstrap --variant=minbase bookworm "$work/rootfs" "$mirror" >"$work/debootstrap.log" 2>&1 ||
    { tail -20 "$work/debootstrap.log" >&2; die "debootstrap failed"; }
  # apt in the images uses the machine's own sources (mirror, updates, security), never a
  # name written in this repository.
  copied=0
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.sources /etc/apt/sources.list.d/*.list; do
    if [ -f "$f" ] && grep -qF "$mirror" "$f"; then
      cp "$f" "$work/rootfs/etc/apt/sources.list.d/$(basename "$f" | sed 's/^sources\.list$/host.list/')"
      copied=1
    fi
  done
  [ "$copied" -eq 0 ] || rm -f "$work/rootfs/etc/apt/sources.list"
  tar -C "$work/rootfs" -c . | dk import - debian:bookworm >/dev/null
  rm -rf "$work/rootfs"
  say "base image made in $((SECONDS - base_start)) s"
fi

# --- 2. Images -------------------------------------------------------------------------------
mib() { echo "$(($(dk image inspect -f '{{.Size}}' "$1") / 1048576)) MiB"; }
say "building $image from docker/Dockerfile"
build_start=$SECONDS
DOCKER_BUILDKIT=1 dk build --progress=plain -f docker/Dockerfile -t "$image" . \
  >"$work/build.log" 2>&1 || { tail -40 "$work/build.log" >&2; die "docker build of $image failed"; }
say "built $image in $((SECONDS - build_start)) s: $(mib "$image") (base debian:bookworm $(mib debian:bookworm))"

check_bin=$build_dir/test/interop/orchard_nav_test_docker_stack_check
foreign_bin=$build_dir/test/interop/orchard_nav_test_foreign_controller
if [ ! -x "$check_bin" ] || [ ! -x "$foreign_bin" ]; then
  [ -f "$build_dir/CMakeCache.txt" ] ||
    die "$build_dir is not a build tree: run scripts/test.sh (or scripts/build.sh) first"
  say "building the host-side programs in $build_dir"
  cmake --build "$build_dir" -j 2 --target orchard_nav_test_docker_stack_check \
    orchard_nav_test_foreign_controller >"$work/host_build.log" 2>&1 ||
    { tail -30 "$work/host_build.log" >&2; die "cannot build the host-side programs"; }
fi
mkdir -p "$work/foreign"
cp "$foreign_bin" "$work/foreign/"
build_start=$SECONDS
DOCKER_BUILDKIT=1 dk build --progress=plain -f docker/foreign_controller.Dockerfile \
  -t "$foreign_image" "$work/foreign" >"$work/foreign_build.log" 2>&1 ||
  { tail -30 "$work/foreign_build.log" >&2; die "docker build of $foreign_image failed"; }
say "built $foreign_image in $((SECONDS - build_start)) s: $(mib "$foreign_image")"

# --- 3. The stack ----------------------------------------------------------------------------
# A ROS domain of our own for the whole check (the lock of test/ros/domain_lease.hpp),
# so that DDS tests running beside it on this host never meet these containers.
domain=""
for i in $(seq 0 199); do
  id=$((10 + ($$ + i) % 200))
  exec {lease_fd}>"/tmp/orchard_nav_domain_${id}.lock"
  if flock -n "$lease_fd"; then
    domain=$id
    break
  fi
  exec {lease_fd}>&-
done
[ -n "$domain" ] || die "every ROS domain id in [10, 210) is held"
bridge_port=$((20000 + domain))
scenario=/opt/orchard_nav/params/scenarios/orchard_avoidance.yaml
export ROS_DOMAIN_ID=$domain ORCHARD_NAV_IMAGE=$image ORCHARD_NAV_USE_SIM_TIME=true
# The scenario's world (alley, one 0.6 x 0.8 m box at x = 8 m) and its node overrides; the sim
# at real time (the machine also runs the three other nodes).
export ORCHARD_NAV_SIM_ROS_ARGS="-p world_file:=$scenario -p real_time_factor:=1.0"
export ORCHARD_NAV_PERCEPTION_ROS_ARGS="-p crop.max_z:=1.1"
export ORCHARD_NAV_PLANNER_ROS_ARGS="-p robot_length:=1.0 -p robot_width:=0.75"
export ORCHARD_NAV_BRIDGE_ROS_ARGS="-p port:=$bridge_port"

cid() { compose ps -q "$1"; }
wait_healthy() {  # wait_healthy SECONDS SERVICE...
  local limit=$1 service status id
  shift
  for service in "$@"; do
    id=$(cid "$service")
    [ -n "$id" ] || die "no container for $service"
    for _ in $(seq "$limit"); do
      status=$(dk inspect -f '{{.State.Status}} {{if .State.Health}}{{.State.Health.Status}}{{end}}' "$id")
      [ "$status" = "running healthy" ] && break
      sleep 1
    done
    [ "$status" = "running healthy" ] || die "$service is not healthy after ${limit} s ($status)"
  done
}
# run_check LOG ARGS...: the host-side check program in the background; sets check_pid.
run_check() {
  local log=$1
  shift
  "$check_bin" "$@" >"$log" 2>&1 &
  check_pid=$!
}
wait_line() {  # wait_line LOG REGEX SECONDS WHAT: waits for a line of the running check
  local _
  for _ in $(seq $(($3 * 5))); do
    grep -qE "$2" "$1" && return 0
    kill -0 "$check_pid" 2>/dev/null || break
    sleep 0.2
  done
  grep -qE "$2" "$1" || die "$4 (the check's output: $(tail -5 "$1" | tr '\n' ' '))"
}
finish_check() {  # finish_check LOG WHAT: waits for the check program and shows its result
  local status=0
  wait "$check_pid" || status=$?
  grep -E '^(RESULT|FAIL|COLLISION)' "$1" | sed 's/^/    /'
  [ "$status" -eq 0 ] || die "$2 (check exit $status)"
}
wall_ns() { date +%s%N; }
first_zero_after() {  # first_zero_after LOG NS: wall time of the first ZERO_TWIST after NS
  sed -n 's/^ZERO_TWIST wall_ns=\([0-9]*\).*/\1/p' "$1" | awk -v t="$2" '$1 > t { print; exit }'
}

say "compose up: sim, perception, planner, track_controller (ROS_DOMAIN_ID=$domain, host network)"
compose_up=1
up_start=$SECONDS
compose up -d --no-build sim perception planner track_controller >"$work/up.log" 2>&1 ||
  { cat "$work/up.log" >&2; die "docker-compose up failed"; }
wait_healthy 120 sim perception planner track_controller
say "all four containers healthy $((SECONDS - up_start)) s after up"

say "run 1: the avoidance scenario's task, 20 m down the alley past the box at x = 8 m"
run_check "$work/run1.log" --goal 20 0 --box 8 0 0.6 0.8 --robot-width 0.75 --timeout 150
finish_check "$work/run1.log" "the robot did not go around the box to the goal"
say "run 1 passed: around the box to the goal, no collision"

# --- 4. HMI ----------------------------------------------------------------------------------
say "bridge (profile hmi) on port $bridge_port"
compose up -d --no-build bridge >>"$work/up.log" 2>&1 || die "docker-compose up bridge failed"
wait_healthy 60 bridge
http_get() {  # http_get EXTRA_HEADERS: one request to the bridge, the answer on stdout
  local conn
  { exec {conn}<>"/dev/tcp/127.0.0.1/$bridge_port"; } 2>/dev/null ||
    die "cannot connect to the bridge on 127.0.0.1:$bridge_port"
  printf 'GET / HTTP/1.1\r\nHost: 127.0.0.1:%s\r\n%s\r\n' "$bridge_port" "$1" >&"$conn"
  # Until the server closes (the page) or 3 s (the WebSocket stays open).
  timeout 3 cat <&"$conn" | tr -d '\000' || true
  exec {conn}>&-
}
page=$(http_get $'Connection: close\r\n')
grep -q '^HTTP/1.1 200' <<<"$page" || die "the mission page: $(head -1 <<<"$page")"
grep -q '<title>orchard_nav mission' <<<"$page" || die "the answer is not the mission page"
say "GET / -> 200, the mission page"
# RFC 6455's example key; its accept value is fixed by the RFC.
handshake=$(http_get $'Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\n')
grep -q '^HTTP/1.1 101' <<<"$handshake" || die "WebSocket handshake: $(head -1 <<<"$handshake")"
grep -qi '^Sec-WebSocket-Accept: s3pPLMBiTxaQ9kYGzzhZRbK+xOo=' <<<"$handshake" ||
  die "WebSocket handshake: wrong Sec-WebSocket-Accept"
grep -qi '^Sec-WebSocket-Protocol: foxglove.websocket.v1' <<<"$handshake" ||
  die "WebSocket handshake: subprotocol foxglove.websocket.v1 not chosen"
grep -q '"op":"serverInfo"' <<<"$handshake" || die "no serverInfo message after the handshake"
say "Foxglove WebSocket handshake -> 101, foxglove.websocket.v1, serverInfo received"
compose stop -t 10 bridge >/dev/null 2>&1

# --- 5. Planner fault ------------------------------------------------------------------------
# A crash, as the restart policy sees one: SIGKILL to the node from outside the container.
# (`docker kill` would not do: Docker takes it as a manual stop, and no restart policy, not
# even "always", restarts a container stopped that way.)
say "run 2: to x = 40 m; the planner's process is killed (SIGKILL) after 3 m"
run_check "$work/run2.log" --goal 40 0 --mark-after 3 --timeout 200
wait_line "$work/run2.log" '^MARK' 120 "the robot did not start run 2"
planner=$(cid planner)
restarts=$(dk inspect -f '{{.RestartCount}}' "$planner")
kill_ns=$(wall_ns)
kill -KILL "$(dk inspect -f '{{.State.Pid}}' "$planner")"
for _ in $(seq 50); do
  [ -n "$(first_zero_after "$work/run2.log" "$kill_ns")" ] && break
  sleep 0.2
done
zero_ns=$(first_zero_after "$work/run2.log" "$kill_ns")
[ -n "$zero_ns" ] || die "no zero Twist on /cmd_vel within 10 s of killing the planner"
say "zero Twist on /cmd_vel $(((zero_ns - kill_ns) / 1000000)) ms after the planner's SIGKILL"
for _ in $(seq 60); do
  [ "$(dk inspect -f '{{.State.Running}} {{.RestartCount}}' "$planner")" = "true $((restarts + 1))" ] && break
  sleep 1
done
[ "$(dk inspect -f '{{.RestartCount}}' "$planner")" -gt "$restarts" ] ||
  die "the restart policy did not bring the planner back within 60 s"
say "the planner is back (restart policy, restart count $(dk inspect -f '{{.RestartCount}}' "$planner"))"
finish_check "$work/run2.log" "run 2 did not complete after the planner restart"
say "run 2 passed: the run completed after the planner's restart"

# --- 6. Controller stop and node swap --------------------------------------------------------
say "run 3: to x = 60 m; docker stop of the track_controller after 3 m"
run_check "$work/run3.log" --goal 60 0 --mark-after 3 --timeout 300
wait_line "$work/run3.log" '^MARK' 120 "the robot did not start run 3"
controller=$(cid track_controller)
stop_ns=$(wall_ns)
compose stop -t 10 track_controller >/dev/null 2>&1
finished=$(dk inspect -f '{{.State.FinishedAt}}' "$controller")
finished_ns=$(date -d "$finished" +%s%N)
code=$(dk inspect -f '{{.State.ExitCode}}' "$controller")
zero_ns=$(first_zero_after "$work/run3.log" "$stop_ns")
[ -n "$zero_ns" ] || die "no zero Twist on /cmd_vel after docker stop of the track_controller"
[ "$zero_ns" -le "$finished_ns" ] ||
  die "the zero Twist came $(((zero_ns - finished_ns) / 1000000)) ms after the controller exited"
[ "$code" -eq 0 ] || die "the track_controller exited with $code on SIGTERM"
say "zero Twist on the wire $(((finished_ns - zero_ns) / 1000000)) ms before the controller exited (exit 0, $(((finished_ns - stop_ns) / 1000000)) ms after docker stop)"

travelled() { sed -n 's/^PROGRESS.* travelled=\([0-9.]*\).*/\1/p' "$1" | tail -1; }
sleep 3
before=$(travelled "$work/run3.log")
say "swap: the Cyclone DDS go-to-goal controller ($foreign_image) in place of ours"
dk run -d --name "$foreign_name" --network host -e ROS_DOMAIN_ID="$domain" "$foreign_image" \
  >/dev/null
moved=""
for _ in $(seq 60); do
  now=$(travelled "$work/run3.log")
  if awk -v a="$before" -v b="$now" 'BEGIN { exit !(b - a >= 1.0) }'; then
    moved=$now
    break
  fi
  sleep 1
done
[ -n "$moved" ] || die "the robot did not move 1 m under the foreign controller within 60 s"
dk logs "$foreign_name" 2>&1 | grep -q '^GOAL 60' || die "the foreign controller got no goal"
say "the foreign controller drove the robot $(awk -v a="$before" -v b="$moved" 'BEGIN { printf "%.2f", b - a }') m"
dk stop -t 10 "$foreign_name" >/dev/null
dk rm -f "$foreign_name" >/dev/null
say "swap back: our track_controller"
compose start track_controller >/dev/null 2>&1 || die "cannot start the track_controller again"
finish_check "$work/run3.log" "run 3 did not reach the goal after the swap back"
say "run 3 passed: stop, swap and swap back, then to the goal"

failed=0
say "PASS: docker check complete in $((SECONDS - t0)) s"
