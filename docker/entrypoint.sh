#!/usr/bin/env bash
# Entry point of the orchard_nav image: runs ONE node executable, replacing this shell (exec),
# so that docker's SIGTERM reaches the node itself (the track_controller then publishes a zero
# Twist before it exits) and the node's exit code is the container's.
#
#   entrypoint.sh NODE [ARGS...]
#
# NODE is an executable name (orchard_nav_perception, orchard_nav_planner,
# orchard_nav_track_controller, orchard_nav_sim, orchard_nav_container) or the same without the
# orchard_nav_ prefix. The node runs as
#
#   NODE [ARGS before --ros-args] --ros-args [--params-file FILE] [$ORCHARD_NAV_ROS_ARGS]
#        [ARGS from the first --ros-args on]
#
# so that what is given to the container comes last and wins over the environment. Environment:
#   ROS_DOMAIN_ID            checked here (integer in [0, 232]) and passed on; unset = 0
#   ORCHARD_NAV_PARAMS_FILE  parameter file; unset = $ORCHARD_NAV_PARAMS_DIR/<node>.yaml when it
#                            exists (not for the container); empty = none
#   ORCHARD_NAV_PARAMS_DIR   default /opt/orchard_nav/params
#   ORCHARD_NAV_ROS_ARGS     extra --ros-args, split at white space (e.g. "-r /odom:=/state
#                            -p use_sim_time:=true"); values with spaces go in ARGS instead
#   ORCHARD_NAV_SHM          1 = also the shared-memory transport (see docker/README.md)
# Exit code 2, with a message, for an unknown NODE, a bad ROS_DOMAIN_ID or a missing parameter
# file; otherwise the node's own exit code.
set -euo pipefail

usage() {
  echo "usage: entrypoint.sh NODE [ARGS...] [--ros-args ...]" >&2
  echo "  NODE: perception, planner, track_controller, sim, container, bridge (or orchard_nav_<NODE>)" >&2
}

fail() {
  echo "orchard_nav entrypoint: $*" >&2
  exit 2
}

if [ "$#" -lt 1 ]; then
  usage
  exit 2
fi

node=${1#orchard_nav_}
shift
case "$node" in
  perception | planner | track_controller | sim | container | bridge) ;;
  *)
    usage
    fail "unknown node '${node}'"
    ;;
esac
executable=orchard_nav_${node}
command -v "$executable" >/dev/null 2>&1 || fail "'${executable}' is not on PATH"

domain=${ROS_DOMAIN_ID:-0}
if ! [[ "$domain" =~ ^[0-9]{1,3}$ ]] || [ "$((10#$domain))" -gt 232 ]; then
  fail "ROS_DOMAIN_ID='${domain}': expected an integer in [0, 232]"
fi
export ROS_DOMAIN_ID=$((10#$domain))

params_dir=${ORCHARD_NAV_PARAMS_DIR:-/opt/orchard_nav/params}
if [ -z "${ORCHARD_NAV_PARAMS_FILE+set}" ]; then
  params_file=""
  if [ "$node" != container ] && [ -f "${params_dir}/${node}.yaml" ]; then
    params_file=${params_dir}/${node}.yaml
  fi
else
  params_file=$ORCHARD_NAV_PARAMS_FILE
  if [ -n "$params_file" ] && [ ! -r "$params_file" ]; then
    fail "ORCHARD_NAV_PARAMS_FILE='${params_file}' is not a readable file (is params/ mounted?)"
  fi
fi

# The container's arguments, split at the first --ros-args.
program_args=()
while [ "$#" -gt 0 ] && [ "$1" != "--ros-args" ]; do
  program_args+=("$1")
  shift
done

ros_args=(--ros-args)
if [ -n "$params_file" ]; then
  ros_args+=(--params-file "$params_file")
fi
read -r -a env_ros_args <<<"${ORCHARD_NAV_ROS_ARGS:-}"
ros_args+=("${env_ros_args[@]}")

exec "$executable" "${program_args[@]}" "${ros_args[@]}" "$@"
