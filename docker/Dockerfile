# orchard_nav node image: one image, any node, one node per container (docker/README.md).
#
#   docker build -f docker/Dockerfile -t orchard_nav .        (from the repository root)
#   docker run --rm --network host orchard_nav track_controller
#
# Stage 1 builds with the same scripts as README.md and .ci/run; stage 2 holds only the node
# executables, params/, the DDS profiles and the shared libraries they link (checked with ldd
# at the end of this file, so a missing library fails the build, not the robot).

FROM debian:bookworm AS build
WORKDIR /src
COPY . /src
RUN bash scripts/install_deps.sh
RUN BUILD_DIR=/build bash scripts/build.sh

FROM debian:bookworm AS runtime
# The Debian packages of every shared library `ldd` lists for the node executables (mapped with
# `dpkg -S`); libc6, libgcc-s1 and zlib1g are in the base image. libpcl-*: perception's filters.
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libfoonathan-memory0.7.2 libtinyxml2-9 libsqlite3-0 \
      libssl3 libyaml-cpp0.7 liboctomap1.9 libstdc++6 libgomp1 liblz4-1 \
      libpcl-common1.13 libpcl-filters1.13 libpcl-kdtree1.13 libpcl-octree1.13 \
      libpcl-sample-consensus1.13 libpcl-search1.13 \
 && rm -rf /var/lib/apt/lists/*

COPY --from=build /build/src/apps/orchard_nav_perception /build/src/apps/orchard_nav_planner \
                  /build/src/apps/orchard_nav_track_controller /build/src/apps/orchard_nav_sim \
                  /build/src/apps/orchard_nav_container /build/src/bridge/orchard_nav_bridge \
                  /opt/orchard_nav/bin/
# The bridge finds its mission page at <bin>/../share/orchard_nav/web/mission.
COPY web/mission/ /opt/orchard_nav/share/orchard_nav/web/mission/
COPY params/ /opt/orchard_nav/params/
COPY docker/fastdds_udp.xml docker/fastdds_shm.xml /opt/orchard_nav/dds/
COPY docker/entrypoint.sh /opt/orchard_nav/bin/entrypoint.sh
RUN chmod 0755 /opt/orchard_nav/bin/* \
 && if ldd /opt/orchard_nav/bin/orchard_nav_* | grep -F 'not found'; then exit 1; fi \
 && useradd --system --uid 10001 --user-group --no-create-home --home-dir /nonexistent \
      --shell /usr/sbin/nologin orchard

ENV PATH=/opt/orchard_nav/bin:$PATH \
    ORCHARD_NAV_PARAMS_DIR=/opt/orchard_nav/params \
    FASTRTPS_DEFAULT_PROFILES_FILE=/opt/orchard_nav/dds/fastdds_udp.xml
# orchard_nav_bridge: Foxglove WebSocket protocol and the mission page (docs/bridge.md).
EXPOSE 8765
USER orchard
WORKDIR /tmp
ENTRYPOINT ["/opt/orchard_nav/bin/entrypoint.sh"]
CMD ["track_controller"]
