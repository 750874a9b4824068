# DDS-Security (SROS2) and the bridge's token, over docker/compose.yaml (docs/security.md):
#
#   ROS_DOMAIN_ID=0 scripts/make_keystore.sh keystore          # once, on a trusted machine
#   openssl rand -hex 24 > bridge_token                          # for --profile hmi
#   openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 825 \
#     -subj /CN=robot -addext subjectAltName=DNS:robot -keyout bridge_key.pem \
#     -out bridge_cert.pem                                       # the bridge's TLS (or your CA's)
#   docker compose -f docker/compose.yaml -f docker/compose.secure.yaml up -d
#
# Every node runs in Enforce mode (no credentials: it exits with status 1) with its own enclave
# (ROS_SECURITY_ENCLAVE_OVERRIDE, so the node's --ros-args stay as compose.yaml sets them).
# Each container gets only its own enclave, the public CA certificates and the signed
# governance, read-only; never private/ (the CA key). ORCHARD_NAV_KEYSTORE (default
# ../keystore, relative to this file), ORCHARD_NAV_BRIDGE_TOKEN_FILE (default ../bridge_token),
# ORCHARD_NAV_BRIDGE_TLS_CERT and ORCHARD_NAV_BRIDGE_TLS_KEY (default ../bridge_cert.pem,
# ../bridge_key.pem) say where they are on the host.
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

  # The bridge: its enclave, and the token and its TLS certificate and key as compose secrets
  # (/run/secrets/…); with a token it listens on every interface, with the certificate it
  # speaks wss:// and https:// only (docs/bridge.md).
  bridge:
    environment:
      <<: *secure
      ROS_SECURITY_ENCLAVE_OVERRIDE: /orchard_nav/bridge
      ORCHARD_NAV_ROS_ARGS: >-
        -p auth_token_file:=/run/secrets/bridge_token
        -p tls_certificate_file:=/run/secrets/bridge_tls_cert
        -p tls_private_key_file:=/run/secrets/bridge_tls_key ${ORCHARD_NAV_BRIDGE_ROS_ARGS:-}
    secrets: [bridge_token, bridge_tls_cert, bridge_tls_key]
    volumes:
      - ../params:/opt/orchard_nav/params:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/public:/keystore/public:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/governance.p7s:/keystore/enclaves/governance.p7s:ro
      - ${ORCHARD_NAV_KEYSTORE:-../keystore}/enclaves/orchard_nav/bridge:/keystore/enclaves/orchard_nav/bridge:ro

secrets:
  bridge_token:
    file: ${ORCHARD_NAV_BRIDGE_TOKEN_FILE:-../bridge_token}
  bridge_tls_cert:
    file: ${ORCHARD_NAV_BRIDGE_TLS_CERT:-../bridge_cert.pem}
  bridge_tls_key:
    file: ${ORCHARD_NAV_BRIDGE_TLS_KEY:-../bridge_key.pem}
