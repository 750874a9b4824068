#!/usr/bin/env bash
# with_domain_lease.sh COMMAND [ARG...]
#
# Runs COMMAND with ROS_DOMAIN_ID set to a domain id of its own, claimed with the exclusive,
# non-blocking flock() on /tmp/orchard_nav_domain_<id>.lock that the GoogleTest leases
# (domain_lease.hpp), the soak programs and scripts/docker_check.sh take. A script test that
# starts nodes runs through it, so no other test, soak or check on this host shares its graph.
# The lock is held until COMMAND and everything it started have exited; COMMAND learns that its
# caller holds it from ORCHARD_NAV_DOMAIN_LOCK_HELD=<id> (orchard_nav/ros/domain_lock.hpp), so
# `orchard_nav run` does not refuse its own domain. Exit status: COMMAND's, or 1 when every id in
# [10, 210) is held.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: with_domain_lease.sh COMMAND [ARG...]" >&2; exit 2; }
for i in $(seq 0 199); do
  id=$((10 + ($$ + i) % 200))
  exec {lease_fd}>"/tmp/orchard_nav_domain_${id}.lock"
  if flock -n "$lease_fd"; then
    export ROS_DOMAIN_ID=$id ORCHARD_NAV_DOMAIN_LOCK_HELD=$id
    exec "$@"
  fi
  exec {lease_fd}>&-
done
echo "with_domain_lease.sh: every ROS domain id in [10, 210) is held" >&2
exit 1
