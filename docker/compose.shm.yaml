# Shared-memory override for hosts where EVERY DDS participant is orchard_nav (Debian's Fast
# DDS 2.9): ROS 2 Jazzy's Fast DDS 2.14 has a different SHM segment layout, so SHM between the
# two fails silently (docs/design.md section 2). UDPv4 stays on for everything SHM cannot reach.
#
#   docker compose -f docker/compose.yaml -f docker/compose.shm.yaml up -d
#
# ipc: host shares the host's /dev/shm (and its size) between the containers, where Fast DDS
# keeps its segments and port files; ORCHARD_NAV_SHM=1 turns SHM on in our nodes
# (src/ros/context.cpp), fastdds_shm.xml in any other Fast DDS 2.9 application.
x-shm: &shm
  ipc: host
  environment:
    ORCHARD_NAV_SHM: "1"
    FASTRTPS_DEFAULT_PROFILES_FILE: /opt/orchard_nav/dds/fastdds_shm.xml

services:
  perception: *shm
  planner: *shm
  track_controller: *shm
  sim: *shm
  bridge: *shm
