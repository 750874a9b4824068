# DDS-Security (SROS2) and the bridge's token, over docker/compose.yaml (docs/security.md):
#
#   ROS_DOMAIN_ID=0 scripts/make_keystore.sh keystore          # once, on a trusted machine
#   openssl rand -hex 24 > bridge_token                          # for --profile hmi
#   docker compose -f docker/compose.yaml -f docker/compose.secure.yaml up -d
#
# Every node runs in Enforce mode (no credentials: it exits with status 1) with its own enclave
# (ROS_SECURITY_ENCLAVE_OVERRIDE, so the node's --ros-args stay as compose.yaml sets them).
# Each container gets only its own enclave, the public CA certificates and the signed
# governance, read-only; never private/ (the CA key). ORCHARD_NAV_KEYSTORE (default
# ../keystore, relative to this file) and ORCHARD_NAV_BRIDGE_TOKEN_FILE (default
# ../bridge_token) say where they are on the host.
x-secure-environment: &secure
  ROS_SECURITY_ENABLE: "true"
  ROS_SECURITY_STRATEGY: Enforce
  ROS_SECURITY_KEYSTORE: /keystore

services:
  perception:
    environment:
      <<: *secure
      ROS_SECURITY_ENCLAVE_OVERRIDE: /orchard_nav/perception
    volumes:
      - ../params:/opt/orchard_nav/params:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/public:/keystore/public:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/governance.p7s:/keystore/enclaves/governance.p7s:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/orchard_nav/perception:/keystore/enclaves/orchard_nav/perception:ro

  planner:
    environment:
      <<: *secure
      ROS_SECURITY_ENCLAVE_OVERRIDE: /orchard_nav/planner
    volumes:
      - ../params:/opt/orchard_nav/params:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/public:/keystore/public:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/governance.p7s:/keystore/enclaves/governance.p7s:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/orchard_nav/planner:/keystore/enclaves/orchard_nav/planner:ro

  track_controller:
    environment:
      <<: *secure
      ROS_SECURITY_ENCLAVE_OVERRIDE: /orchard_nav/track_controller
    volumes:
      - ../params:/opt/orchard_nav/params:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/public:/keystore/public:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/governance.p7s:/keystore/enclaves/governance.p7s:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/orchard_nav/track_controller:/keystore/enclaves/orchard_nav/track_controller:ro

  sim:
    environment:
      <<: *secure
      ROS_SECURITY_ENCLAVE_OVERRIDE: /orchard_nav/sim
    volumes:
      - ../params:/opt/orchard_nav/params:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/public:/keystore/public:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/governance.p7s:/keystore/enclaves/governance.p7s:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/orchard_nav/sim:/keystore/enclaves/orchard_nav/sim:ro

  # The bridge: its enclave, and the token as a compose secret (/run/secrets/bridge_token);
  # with a token it listens on every interface (docs/bridge.md). No TLS yet: use a VPN or an
  # SSH tunnel on a shared network.
  bridge:
    environment:
      <<: *secure
      ROS_SECURITY_ENCLAVE_OVERRIDE: /orchard_nav/bridge
      ORCHARD_NAV_ROS_ARGS: >-
        -p auth_token_file:=/run/secrets/bridge_token ${ORCHARD_NAV_BRIDGE_ROS_ARGS:-}
    secrets: [bridge_token]
    volumes:
      - ../params:/opt/orchard_nav/params:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/public:/keystore/public:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/governance.p7s:/keystore/enclaves/governance.p7s:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/orchard_nav/bridge:/keystore/enclaves/orchard_nav/bridge:ro

secrets:
  bridge_token:
    file: ${ORCHARD_NAV_BRIDGE_TOKEN_FILE:-../bridge_token}
