#!/usr/bin/env bash
# HEALTHCHECK of the orchard_nav image: exit 0 when the node is up, 1 (with the reason) when not.
# "Up" means: PID 1 is one of our node executables (the entrypoint execs it), it is neither a
# zombie nor stopped, and it owns a UDP socket bound to its domain's discovery port
#   7400 + 250 * ROS_DOMAIN_ID        (RTPS well-known multicast port, PB + DG * domain + d0)
# i.e. its DDS participant exists. Reads /proc only; no DDS traffic of its own, so the probe
# never shows up in the ROS graph.
set -uo pipefail

exe=$(readlink /proc/1/exe 2>/dev/null) || { echo "cannot read /proc/1/exe"; exit 1; }
case "$exe" in
  */orchard_nav_*) ;;
  *)
    echo "PID 1 is ${exe}, not an orchard_nav node"
    exit 1
    ;;
esac
state=$(sed -n 's/^State:[[:space:]]*\([A-Z]\).*/\1/p' /proc/1/status)
case "$state" in
  Z | T | X)
    echo "$(basename "$exe") is in state ${state}"
    exit 1
    ;;
esac

domain=$((10#${ROS_DOMAIN_ID:-0}))
port=$(printf '%04X' $((7400 + 250 * domain)))
# Socket inodes of PID 1, then the UDP sockets (IPv4) on the discovery port.
inodes=$(find /proc/1/fd -lname 'socket:*' -printf '%l\n' 2>/dev/null | tr -dc '0-9\n')
while read -r _ local _ _ _ _ _ _ _ inode _; do
  if [ "${local##*:}" = "$port" ] && grep -qx "$inode" <<<"$inodes"; then
    echo "$(basename "$exe") is up in DDS domain ${domain}"
    exit 0
  fi
done < <(tail -n +2 /proc/net/udp)
echo "$(basename "$exe") has no DDS participant in domain ${domain} (no socket on port $((16#$port)))"
exit 1
