#!/usr/bin/env bash
# Runs the DDS, reliability and bridge tests of an existing build (${BUILD_DIR:-build}) the way a
# ROS developer's shell would: ROS_DOMAIN_ID and friends exported to values that, were a test
# process or one of its children to see them, would put it on another domain, turn discovery off
# or to a server that does not exist, ask for security without a keystore, or move the Cyclone
# peers to an interface that does not exist. Every test must still pass (test/ros/
# test_environment.hpp: each test process clears them and leases its own domain).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
export ROS_DOMAIN_ID=42
export ROS_LOCALHOST_ONLY=1
export ROS_AUTOMATIC_DISCOVERY_RANGE=OFF
export ROS_STATIC_PEERS=192.0.2.1
export ROS_DISCOVERY_SERVER=192.0.2.1:11811 ROS_SUPER_CLIENT=TRUE
export ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce ROS_SECURITY_KEYSTORE=/nonexistent
export FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/docker/fastdds_shm.xml
export ORCHARD_NAV_SHM=1
export RMW_IMPLEMENTATION=rmw_cyclonedds_cpp
export CYCLONEDDS_URI='<CycloneDDS><Domain><General><Interfaces><NetworkInterface name="nonexistent0"/></Interfaces></General></Domain></CycloneDDS>'
# A test that fails is run once more (its first failure stays in the log): the multi-process
# DDS tests meet discovery and security-handshake time-outs of Debian's Fast DDS 2.9.1 now and then on
# a loaded 2-core machine; a test that fails twice fails the run.
ctest --test-dir "$build_dir" --output-on-failure --timeout 300 --repeat until-pass:2 -L 'dds|reliability|bridge' "$@"
