<?xml version="1.0" encoding="UTF-8"?>
<!-- The orchard_nav nodes' DDS permissions, in SROS2's policy format (version 0.2.0): one
     enclave per node process, each profile listing exactly the topics and services that node
     opens with its shipped parameters and default names (docs/design.md, the topics table). scripts/
     make_keystore.sh turns it into signed permissions; `ros2 security create_permission
     KEYSTORE /orchard_nav/sim params/security/policy.xml` on a Jazzy machine does the same.
     Every participant also gets ros_discovery_info, as rmw_fastrtps needs it; every node's
     profile has what each rclcpp node opens as well: /rosout, /parameter_events and the six
     parameter services (sros2's node template does the same).
     A node remapped to other names needs a profile with those names: under DDS-Security a
     topic missing here makes the node fail at start (default DENY). -->
<policy version="0.2.0">
  <enclaves>
    <enclave path="/orchard_nav/sim">
      <profiles>
        <profile ns="/" node="sim">
          <topics publish="ALLOW">
            <topic>/rosout</topic>
            <topic>/parameter_events</topic>
            <topic>/tf_static</topic>
            <topic>/clock</topic>
            <topic>odom</topic>
            <topic>/tf</topic>
            <topic>ouster/points</topic>
            <topic>sim/ground_truth</topic>
            <topic>sim/collision</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>cmd_vel</topic>
          </topics>
          <services reply="ALLOW">
            <service>~/get_parameters</service>
            <service>~/get_parameter_types</service>
            <service>~/list_parameters</service>
            <service>~/describe_parameters</service>
            <service>~/set_parameters</service>
            <service>~/set_parameters_atomically</service>
            <service>~/get_type_description</service>
          </services>
        </profile>
      </profiles>
    </enclave>
    <enclave path="/orchard_nav/perception">
      <profiles>
        <profile ns="/" node="perception">
          <topics publish="ALLOW">
            <topic>/rosout</topic>
            <topic>/parameter_events</topic>
            <topic>obstacle_points</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>/tf_static</topic>
            <topic>odom</topic>
            <topic>ouster/points</topic>
            <topic>/clock</topic>
          </topics>
          <services reply="ALLOW">
            <service>~/get_parameters</service>
            <service>~/get_parameter_types</service>
            <service>~/list_parameters</service>
            <service>~/describe_parameters</service>
            <service>~/set_parameters</service>
            <service>~/set_parameters_atomically</service>
            <service>~/get_type_description</service>
          </services>
        </profile>
      </profiles>
    </enclave>
    <enclave path="/orchard_nav/planner">
      <profiles>
        <profile ns="/" node="planner">
          <topics publish="ALLOW">
            <topic>/rosout</topic>
            <topic>/parameter_events</topic>
            <topic>local_plan</topic>
            <topic>guide_path</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>odom</topic>
            <topic>obstacle_points</topic>
            <topic>plan</topic>
            <topic>waypoints</topic>
            <topic>waypoint_speeds</topic>
            <topic>/clock</topic>
          </topics>
          <services reply="ALLOW">
            <service>~/get_parameters</service>
            <service>~/get_parameter_types</service>
            <service>~/list_parameters</service>
            <service>~/describe_parameters</service>
            <service>~/set_parameters</service>
            <service>~/set_parameters_atomically</service>
            <service>~/get_type_description</service>
          </services>
        </profile>
      </profiles>
    </enclave>
    <enclave path="/orchard_nav/track_controller">
      <profiles>
        <profile ns="/" node="track_controller">
          <topics publish="ALLOW">
            <topic>/rosout</topic>
            <topic>/parameter_events</topic>
            <topic>cmd_vel</topic>
            <topic>~/status</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>odom</topic>
            <topic>local_plan</topic>
            <topic>waypoints</topic>
            <topic>waypoint_speeds</topic>
            <topic>/clock</topic>
          </topics>
          <services reply="ALLOW">
            <service>~/get_parameters</service>
            <service>~/get_parameter_types</service>
            <service>~/list_parameters</service>
            <service>~/describe_parameters</service>
            <service>~/set_parameters</service>
            <service>~/set_parameters_atomically</service>
            <service>~/get_type_description</service>
            <service>~/start</service>
            <service>~/stop</service>
            <service>~/reset</service>
          </services>
        </profile>
      </profiles>
    </enclave>
    <!-- The Foxglove bridge with params/bridge.yaml: reads what it relays, publishes what clients
         may publish, calls the Trigger services. -->
    <enclave path="/orchard_nav/bridge">
      <profiles>
        <profile ns="/" node="bridge">
          <topics subscribe="ALLOW">
            <topic>odom</topic>
            <topic>sim/ground_truth</topic>
            <topic>/tf</topic>
            <topic>obstacle_points</topic>
            <topic>ouster/points</topic>
            <topic>local_plan</topic>
            <topic>guide_path</topic>
            <topic>plan</topic>
            <topic>waypoints</topic>
            <topic>waypoint_speeds</topic>
            <topic>cmd_vel</topic>
            <topic>track_controller/status</topic>
            <topic>/clock</topic>
          </topics>
          <topics publish="ALLOW">
            <topic>/rosout</topic>
            <topic>/parameter_events</topic>
            <topic>waypoints</topic>
            <topic>waypoint_speeds</topic>
          </topics>
          <services request="ALLOW">
            <service>track_controller/start</service>
            <service>track_controller/stop</service>
            <service>track_controller/reset</service>
          </services>
          <services reply="ALLOW">
            <service>~/get_parameters</service>
            <service>~/get_parameter_types</service>
            <service>~/list_parameters</service>
            <service>~/describe_parameters</service>
            <service>~/set_parameters</service>
            <service>~/set_parameters_atomically</service>
            <service>~/get_type_description</service>
          </services>
        </profile>
      </profiles>
    </enclave>
    <!-- Whoever gives the robot its mission (the operator HMI, `orchard_nav demo`). -->
    <enclave path="/orchard_nav/operator">
      <profiles>
        <profile ns="/" node="operator">
          <topics publish="ALLOW">
            <topic>plan</topic>
            <topic>waypoints</topic>
            <topic>waypoint_speeds</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>odom</topic>
            <topic>local_plan</topic>
            <topic>track_controller/status</topic>
          </topics>
          <services request="ALLOW">
            <service>track_controller/start</service>
            <service>track_controller/stop</service>
            <service>track_controller/reset</service>
          </services>
        </profile>
      </profiles>
    </enclave>
    <!-- `orchard_nav run` with a keystore (node orchard_nav_runner): publishes the mission (and the
         oracle obstacle cloud when no perception node runs), reads the ground truth and the
         collisions, and records every topic of the trial (src/runner/trial.cpp). -->
    <enclave path="/orchard_nav/runner">
      <profiles>
        <profile ns="/" node="orchard_nav_runner">
          <topics publish="ALLOW">
            <topic>/rosout</topic>
            <topic>/parameter_events</topic>
            <topic>plan</topic>
            <topic>waypoints</topic>
            <topic>waypoint_speeds</topic>
            <topic>obstacle_points</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>/clock</topic>
            <topic>odom</topic>
            <topic>/tf</topic>
            <topic>ouster/points</topic>
            <topic>sim/ground_truth</topic>
            <topic>sim/collision</topic>
            <topic>cmd_vel</topic>
            <topic>obstacle_points</topic>
            <topic>plan</topic>
            <topic>local_plan</topic>
            <topic>guide_path</topic>
            <topic>waypoints</topic>
            <topic>waypoint_speeds</topic>
          </topics>
          <services reply="ALLOW">
            <service>~/get_parameters</service>
            <service>~/get_parameter_types</service>
            <service>~/list_parameters</service>
            <service>~/describe_parameters</service>
            <service>~/set_parameters</service>
            <service>~/set_parameters_atomically</service>
            <service>~/get_type_description</service>
          </services>
        </profile>
      </profiles>
    </enclave>
  </enclaves>
</policy>
