<?xml version="1.0" encoding="UTF-8"?>
<!-- The test side's enclaves (SROS2 policy format), next to params/security/policy.xml's. -->
<policy version="0.2.0">
  <enclaves>
    <!-- Gives the planner its task and watches the simulator's true pose. -->
    <enclave path="/test/mission">
      <profiles>
        <profile ns="/" node="mission">
          <topics publish="ALLOW">
            <topic>plan</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>sim/ground_truth</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
    <!-- Allowed to drive: the positive control of the "cannot drive" tests. -->
    <enclave path="/test/driver">
      <profiles>
        <profile ns="/" node="driver">
          <topics publish="ALLOW">
            <topic>cmd_vel</topic>
            <topic>waypoints</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
    <!-- A valid identity whose permissions allow subscribing /odom and nothing else. -->
    <enclave path="/test/odom_reader">
      <profiles>
        <profile ns="/" node="odom_reader">
          <topics subscribe="ALLOW">
            <topic>odom</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
  </enclaves>
</policy>
