# orchard_nav on the robot: one container per node, host networking, UDPv4 (docker/README.md).
#
#   docker compose -f docker/compose.yaml up -d                   # perception, planner, controller
#   ORCHARD_NAV_USE_SIM_TIME=true docker compose -f docker/compose.yaml --profile demo up
#                                                                  # ... plus the simulator
#   docker compose -f docker/compose.yaml -f docker/compose.shm.yaml up -d
#                                                                  # shared memory, all-ours hosts only
#
# Per service: the parameter file comes from the mounted params/ (edit it on the host, restart
# the service); ORCHARD_NAV_<NODE>_ROS_ARGS adds --ros-args (remaps, -p overrides) to that node
# only. To swap one of our nodes for the integrator's, stop or scale that service to 0
# (`docker compose stop planner`) and start theirs on the same ROS_DOMAIN_ID.
x-node: &node
  image: ${ORCHARD_NAV_IMAGE:-orchard_nav:latest}
  build:
    context: ..
    dockerfile: docker/Dockerfile
  network_mode: host
  # A node that dies (crash, SIGKILL, OOM kill) is restarted; `docker stop`/`docker kill` are
  # manual stops, after which Docker restarts nothing (scripts/docker_check.sh checks both).
  restart: unless-stopped
  # SIGTERM goes to the node (the entrypoint execs it); the track_controller then publishes a
  # zero Twist and waits for its acknowledgement, well within this grace period.
  stop_signal: SIGTERM
  stop_grace_period: 10s
  volumes:
    - ../params:/opt/orchard_nav/params:ro

x-environment: &environment
  ROS_DOMAIN_ID: ${ROS_DOMAIN_ID:-0}
  # Read by Fast DDS applications that use the default profile; orchard_nav's nodes set the
  # same UDP-only transport in code (docker/README.md, "DDS profiles").
  FASTRTPS_DEFAULT_PROFILES_FILE: /opt/orchard_nav/dds/fastdds_udp.xml
  ORCHARD_NAV_SHM: "0"

services:
  perception:
    <<: *node
    command: ["perception"]
    environment:
      <<: *environment
      ORCHARD_NAV_PARAMS_FILE: /opt/orchard_nav/params/perception.yaml
      ORCHARD_NAV_ROS_ARGS: >-
        -p use_sim_time:=${ORCHARD_NAV_USE_SIM_TIME:-false} ${ORCHARD_NAV_PERCEPTION_ROS_ARGS:-}

  planner:
    <<: *node
    command: ["planner"]
    environment:
      <<: *environment
      ORCHARD_NAV_PARAMS_FILE: /opt/orchard_nav/params/planner.yaml
      ORCHARD_NAV_ROS_ARGS: >-
        -p use_sim_time:=${ORCHARD_NAV_USE_SIM_TIME:-false} ${ORCHARD_NAV_PLANNER_ROS_ARGS:-}

  track_controller:
    <<: *node
    command: ["track_controller"]
    environment:
      <<: *environment
      ORCHARD_NAV_PARAMS_FILE: /opt/orchard_nav/params/track_controller.yaml
      ORCHARD_NAV_ROS_ARGS: >-
        -p use_sim_time:=${ORCHARD_NAV_USE_SIM_TIME:-false}
        ${ORCHARD_NAV_TRACK_CONTROLLER_ROS_ARGS:-}

  # The orchard simulator in place of the robot (LiDAR driver, localisation, chassis): only with
  # `--profile demo`. It is the /clock source, so the other nodes should then run with
  # ORCHARD_NAV_USE_SIM_TIME=true. It never restarts by itself (a restarted sim starts over).
  sim:
    <<: *node
    profiles: ["demo"]
    restart: "no"
    command: ["sim"]
    environment:
      <<: *environment
      ORCHARD_NAV_PARAMS_FILE: /opt/orchard_nav/params/sim.yaml
      ORCHARD_NAV_ROS_ARGS: ${ORCHARD_NAV_SIM_ROS_ARGS:-}

  # The operator's HMI (docs/bridge.md): the Foxglove app connects to ws://<robot>:8765, the
  # mission page is http://<robot>:8765/. Only with `--profile hmi`.
  bridge:
    <<: *node
    profiles: ["hmi"]
    command: ["bridge"]
    environment:
      <<: *environment
      ORCHARD_NAV_PARAMS_FILE: /opt/orchard_nav/params/bridge.yaml
      ORCHARD_NAV_ROS_ARGS: ${ORCHARD_NAV_BRIDGE_ROS_ARGS:-}
