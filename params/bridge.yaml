# Parameters of the bridge node (orchard_nav_bridge), with their defaults: a Foxglove WebSocket
# server (subprotocols foxglove.websocket.v1 and foxglove.sdk.v1) that relays ROS topics as
# CDR, lets clients publish the mission and call the track controller's services, and serves
# the mission page (web/mission/) over HTTP (HTTPS with a certificate) on the same port. Usage: docs/bridge.md.
# Topic and service names are ROS names; --ros-args remaps (-r /odom:=/robot/odom) apply to them.
bridge:
  ros__parameters:
    port: 8765                 # TCP port of the WebSocket and HTTP server; 0 = any free port (logged) [-], [0, 65535]
    address: ""                # interface address to listen on: 0.0.0.0 all IPv4, 127.0.0.1 this host only, :: all IPv6; "" = 0.0.0.0 with auth_token_file, 127.0.0.1 without
    auth_token_file: ""        # file with the token clients must present (Authorization: Bearer, ws://host:8765/?token=, or the mission page's login); >= 16 of A-Z a-z 0-9 . _ ~ -; "" = no authentication (docs/security.md)
    max_clients: 8             # WebSocket clients at once; one more gets HTTP 503 [-], [1, 256]
    tls_certificate_file: ""   # PEM certificate (chain) of the server; with tls_private_key_file: wss:// and https:// only (TLS 1.2+); "" = ws:// and http:// (docs/bridge.md)
    tls_private_key_file: ""   # PEM private key of tls_certificate_file; both or neither
    # Relayed topics: a DDS reader per topic exists only while at least one client subscribes.
    # topic_types[i] (pkg/msg/Name) and topic_qos[i] belong to topics[i]; the three lists have
    # the same length. QoS: best_effort (keep last 5; reads reliable and best-effort writers),
    # reliable (keep last 10; reliable writers only), latched (reliable, transient local, depth 1:
    # gets the last sample published before the client subscribed).
    topics:      [/odom,                 /sim/ground_truth,     /tf,                    /obstacle_points,            /ouster/points,              /local_plan,       /guide_path,       /plan,             /waypoints,                  /waypoint_speeds,               /cmd_vel,                /track_controller/status]
    topic_types: [nav_msgs/msg/Odometry, nav_msgs/msg/Odometry, tf2_msgs/msg/TFMessage, sensor_msgs/msg/PointCloud2, sensor_msgs/msg/PointCloud2, nav_msgs/msg/Path, nav_msgs/msg/Path, nav_msgs/msg/Path, geometry_msgs/msg/PoseArray, std_msgs/msg/Float32MultiArray, geometry_msgs/msg/Twist, std_msgs/msg/String]
    topic_qos:   [best_effort,           best_effort,           best_effort,            best_effort,                 best_effort,                 reliable,          reliable,          latched,           latched,                     latched,                        best_effort,             latched]
    # Topics clients may publish through clientPublish (anything else is refused with a status);
    # their writers are latched (reliable, transient local, depth 1), as docs/design.md gives the
    # mission.
    client_publish_topics: [/waypoints,                  /waypoint_speeds]
    client_publish_types:  [geometry_msgs/msg/PoseArray, std_msgs/msg/Float32MultiArray]
    # std_srvs/srv/Trigger services clients may call.
    trigger_services: [/track_controller/start, /track_controller/stop, /track_controller/reset]
    max_message_bytes: 4194304       # largest client message handled; a larger one gets an error status, one over twice this closes the connection (1009) [bytes], [1024, 268435456]
    send_buffer_limit_bytes: 16777216  # per-client send backlog above which message data to that client is dropped (with a warning status) [bytes], [1024, 1073741824]
    service_timeout: 5.0             # a service call without a reply after this gets a serviceCallFailure [s], [0.1, 600]
    web_root: ""                     # folder the mission page is served from (must hold index.html); "" = web/mission of the source tree, else <prefix>/share/orchard_nav/web/mission of an install
