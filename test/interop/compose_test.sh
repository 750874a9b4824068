#!/usr/bin/env bash
# docker/compose.yaml (alone, with --profile demo, and with docker/compose.shm.yaml) parses and
# resolves to what docker/README.md describes. Uses Debian's docker-compose (1.29, `config`
# needs no engine); exit 77 (CTest: skipped) when it is not installed.
#   compose_test.sh REPO_ROOT
set -uo pipefail
root=${1:?usage: compose_test.sh REPO_ROOT}
if ! command -v docker-compose >/dev/null 2>&1; then
  echo "docker-compose is not installed (apt-get install docker-compose): skipped"
  exit 77
fi
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
config() {
  env -u ROS_DOMAIN_ID -u ORCHARD_NAV_USE_SIM_TIME "$@" 2>&1
}

udp=$(config docker-compose -f "$root/docker/compose.yaml" config) || fail "compose.yaml: $udp"
shm=$(config docker-compose -f "$root/docker/compose.yaml" -f "$root/docker/compose.shm.yaml" \
  --profile demo config) || fail "compose.yaml + compose.shm.yaml: $shm"
demo=$(config ROS_DOMAIN_ID=7 ORCHARD_NAV_USE_SIM_TIME=true \
  ORCHARD_NAV_PLANNER_ROS_ARGS="-r /odom:=/state" \
  docker-compose -f "$root/docker/compose.yaml" --profile demo config) || fail "demo: $demo"

count() { grep -c -- "$2" <<<"$1"; }
# docker-compose 1.29 `config` lists the services of every profile.
services="perception planner track_controller sim bridge"
n=5
for service in $services; do
  grep -q "^  ${service}:$" <<<"$udp" || fail "no service $service"
done
[ "$(count "$udp" 'network_mode: host')" -eq $n ] || fail "every service must use host networking"
[ "$(count "$udp" 'fastdds_udp.xml')" -eq $n ] || fail "UDP profile must be the default"
[ "$(count "$udp" "ORCHARD_NAV_SHM: '0'")" -eq $n ] || fail "SHM must be off by default"
grep -q 'ipc:' <<<"$udp" && fail "ipc must not be shared without compose.shm.yaml"
[ "$(count "$udp" 'params:/opt/orchard_nav/params:ro')" -eq $n ] || fail "params/ must be mounted"
grep -A1 '^    profiles:' <<<"$udp" | grep -q -- '- demo' || fail "sim must be in profile demo"
grep -A1 '^    profiles:' <<<"$udp" | grep -q -- '- hmi' || fail "bridge must be in profile hmi"
[ "$(count "$shm" 'ipc: host')" -eq $n ] || fail "compose.shm.yaml: ipc: host on every service"
[ "$(count "$shm" "ORCHARD_NAV_SHM: '1'")" -eq $n ] || fail "compose.shm.yaml: ORCHARD_NAV_SHM=1"
[ "$(count "$shm" 'fastdds_shm.xml')" -eq $n ] || fail "compose.shm.yaml: the SHM profile"
[ "$(count "$demo" "ROS_DOMAIN_ID: '7'")" -eq $n ] || fail "ROS_DOMAIN_ID not passed to every node"
grep -q 'ORCHARD_NAV_ROS_ARGS: -p use_sim_time:=true -r /odom:=/state' <<<"$demo" ||
  fail "planner's --ros-args from the environment"
[ "$(count "$demo" 'use_sim_time:=true')" -eq 3 ] || fail "use_sim_time for the three nodes only"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "compose: all checks passed"
