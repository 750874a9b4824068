<?xml version="1.0" encoding="UTF-8"?>
<!-- The DDS permissions of the open-loop soak program (orchard_nav_soak), in SROS2's policy
     format, for a secured soak (docs/security.md, "What encryption costs"): it plays the LiDAR
     and the localisation and records what the nodes publish. Add it to a keystore made from
     params/security/policy.xml (the nodes' enclaves) by running scripts/make_keystore.sh
     KEYSTORE once without and once with this file as its policy option (docs/security.md). -->
<policy version="0.2.0">
  <enclaves>
    <enclave path="/orchard_nav/soak">
      <profiles>
        <profile ns="/" node="soak">
          <topics publish="ALLOW">
            <topic>/rosout</topic>
            <topic>/parameter_events</topic>
            <topic>/ouster/points</topic>
            <topic>/odom</topic>
            <topic>/plan</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>/obstacle_points</topic>
            <topic>/local_plan</topic>
            <topic>/cmd_vel</topic>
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
