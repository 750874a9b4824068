# A node from another DDS vendor for the node-swap check (scripts/docker_check.sh): the Cyclone
# DDS go-to-goal controller of test/interop/foreign_controller.c, in place of orchard_nav's
# track_controller. It is built with the tests (its types come from our IDL through Cyclone's
# idlc, cmake/cyclone_test_programs.cmake); the build context is a folder holding only that
# executable, so this image has Debian's Cyclone DDS runtime and nothing of orchard_nav.
#
#   docker build -f docker/foreign_controller.Dockerfile -t orchard_nav_foreign_controller DIR
FROM debian:bookworm
RUN echo force-unsafe-io >/etc/dpkg/dpkg.cfg.d/unsafe-io \
 && apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends libddsc0debian \
 && rm -rf /var/lib/apt/lists/*
COPY orchard_nav_test_foreign_controller /usr/local/bin/foreign_controller
RUN chmod 0755 /usr/local/bin/foreign_controller \
 && if ldd /usr/local/bin/foreign_controller | grep -F 'not found'; then exit 1; fi \
 && useradd --system --uid 10002 --user-group --no-create-home --home-dir /nonexistent \
      --shell /usr/sbin/nologin foreign
USER foreign
ENTRYPOINT ["/usr/local/bin/foreign_controller"]
