<?xml version="1.0" encoding="UTF-8"?>
<!--
  orchard_nav robot profile: UDPv4 only, 16 MB socket buffers.

  Why: a 64 x 2048 Ouster cloud is up to ~6 MB (4 MB at 1024 columns); at 10 Hz it arrives as
  bursts of ~64 kB datagrams that the kernel must hold until the reader thread drains them. A
  16 MB buffer holds more than two such clouds. The kernel caps what a socket may ask for at
  net.core.rmem_max / net.core.wmem_max: set them on the HOST (docker/sysctl-orchard-nav.conf),
  a container with host networking cannot raise them.

  UDP only (no shared memory): Debian's Fast DDS 2.9.1 and ROS 2 Jazzy's Fast DDS 2.14 use
  different shared-memory segment layouts, so SHM between them fails silently (docs/design.md
  section 2).

  Who reads it: Fast DDS applications that create their participant from the default profile,
  e.g. the integrator's ROS 2 Jazzy containers (rmw_fastrtps_cpp) with
  FASTRTPS_DEFAULT_PROFILES_FILE (or FASTDDS_DEFAULT_PROFILES_FILE) pointing here. orchard_nav's
  own nodes build the same settings in code (src/ros/context.cpp) and do not take transports
  from this file; see docker/README.md.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>orchard_nav_udpv4</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>16777216</sendBufferSize>
        <receiveBufferSize>16777216</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="orchard_nav_udp" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>orchard_nav_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <sendSocketBufferSize>16777216</sendSocketBufferSize>
        <listenSocketBufferSize>16777216</listenSocketBufferSize>
      </rtps>
    </participant>
  </profiles>
</dds>
