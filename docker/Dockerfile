# orchard_nav node image: one image, any node, one node per container (docker/README.md).
#
#   docker build -f docker/Dockerfile -t orchard_nav .        (from the repository root)
#   docker run --rm --network host orchard_nav track_controller
#
# Stage 1 builds only the node executables (no tests, benchmarks, fuzzers, CLI or reports);
# stage 2 holds those executables, params/, the DDS profiles and the shared libraries they link
# (checked with ldd at the end of this file, so a missing library fails the build, not the
# robot). scripts/docker_check.sh builds and runs it in CI.

FROM debian:bookworm AS build
# The packages of scripts/install_deps.sh that the node executables need to build (the test
# interop_dockerfile checks that each is listed there). Before COPY, so that a source change
# reuses this layer. dpkg without fsync: a half-written image layer is thrown away anyway, and
# fsync on overlayfs makes the install several times slower.
RUN echo force-unsafe-io >/etc/dpkg/dpkg.cfg.d/unsafe-io \
 && apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake ninja-build pkg-config \
      libfastrtps-dev libfastcdr-dev fastddsgen \
      libeigen3-dev libpcl-dev liboctomap-dev libyaml-cpp-dev liblbfgspp-dev libnanoflann-dev \
      nlohmann-json3-dev libcli11-dev libssl-dev zlib1g-dev libwebsocketpp-dev libasio-dev \
 && rm -rf /var/lib/apt/lists/*
# Only what the build reads, so that a change to the docs, params/, web/ or the tests reuses the
# compiled layer.
WORKDIR /src
COPY CMakeLists.txt /src/
COPY cmake/ /src/cmake/
COPY idl/ /src/idl/
COPY include/ /src/include/
COPY src/ /src/src/
# Parallel compile jobs: 2 by default (a 2-core robot or CI machine); --build-arg JOBS=n.
ARG JOBS=2
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DORCHARD_NAV_BUILD_TESTS=OFF -DORCHARD_NAV_BUILD_BENCHMARKS=OFF \
      "-DORCHARD_NAV_PARTS=geometry;parameters;controller;planner;perception;sim;msgs;ros;components;apps;bridge" \
 && cmake --build /build -j "${JOBS}" --target \
      orchard_nav_perception_node orchard_nav_planner_node orchard_nav_track_controller \
      orchard_nav_sim_node orchard_nav_container orchard_nav_bridge

FROM debian:bookworm AS runtime
# The Debian packages of every shared library `ldd` lists for the node executables (mapped with
# `dpkg -S`); libc6, libgcc-s1 and zlib1g are in the base image. libpcl-*: perception's filters.
RUN echo force-unsafe-io >/etc/dpkg/dpkg.cfg.d/unsafe-io \
 && apt-get update \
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
COPY docker/entrypoint.sh docker/healthcheck.sh /opt/orchard_nav/bin/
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
# Up = the node (PID 1) runs and has joined its DDS domain (docker/healthcheck.sh).
HEALTHCHECK --interval=10s --timeout=5s --start-period=20s --retries=3 \
  CMD ["/opt/orchard_nav/bin/healthcheck.sh"]
ENTRYPOINT ["/opt/orchard_nav/bin/entrypoint.sh"]
CMD ["track_controller"]
