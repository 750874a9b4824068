#!/usr/bin/env bash
# HEALTHCHECK of the orchard_nav image: exit 0 when the node is up, 1 (with the reason) when not.
# "Up" means: PID 1 is one of our node executables (the entrypoint execs it), it is neither a
# zombie nor stopped, and it owns a UDP socket bound to one of its domain's discovery ports
#   7400 + 250 * ROS_DOMAIN_ID            (RTPS well-known multicast port, PB + DG * domain + d0)
#   7410 + 250 * ROS_DOMAIN_ID + 2 * i    (metatraffic unicast of participant i, d1 + PG * i)
# i.e. its DDS participant exists. The unicast port is the one a participant has when
# ROS_AUTOMATIC_DISCOVERY_RANGE is LOCALHOST or OFF, or under a discovery server (no multicast). Reads /proc only; no DDS traffic of its own, so the probe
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
multicast_port=$((7400 + 250 * domain))
is_discovery_port() {
  local p=$((16#$1))
  [ "$p" -eq "$multicast_port" ] ||
    { [ "$p" -ge $((multicast_port + 10)) ] && [ "$p" -lt $((multicast_port + 250)) ] &&
      [ $(((p - multicast_port - 10) % 2)) -eq 0 ]; }
}
# Socket inodes of PID 1, then the UDP sockets (IPv4) on a discovery port.
inodes=$(find /proc/1/fd -lname 'socket:*' -printf '%l\n' 2>/dev/null | tr -dc '0-9\n')
while read -r _ local _ _ _ _ _ _ _ inode _; do
  if is_discovery_port "${local##*:}" && grep -qx "$inode" <<<"$inodes"; then
    echo "$(basename "$exe") is up in DDS domain ${domain}"
    exit 0
  fi
done < <(tail -n +2 /proc/net/udp)
echo "$(basename "$exe") has no DDS participant in domain ${domain} (no socket on port ${multicast_port} nor on a unicast discovery port)"
exit 1
