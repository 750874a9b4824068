<?xml version="1.0" encoding="UTF-8"?>
<!--
  orchard_nav all-ours profile: shared memory first, UDPv4 for everything else, 16 MB socket
  buffers. ONLY for hosts where every DDS participant is Debian's Fast DDS 2.9 (orchard_nav
  nodes or tools built against the same library): Jazzy's Fast DDS 2.14 has a different SHM
  segment layout and SHM between the two fails silently (docs/design.md section 2). Needs the
  containers to share /dev/shm (compose `ipc: host`, docker/compose.shm.yaml).

  The SHM segment (one per participant, in /dev/shm) holds 32 MB, several 6 MB clouds; a
  message larger than a segment could never be delivered over SHM.

  orchard_nav's own nodes switch SHM on with ORCHARD_NAV_SHM=1 (src/ros/context.cpp) and do not
  take transports from this file; see docker/README.md.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>orchard_nav_shm</transport_id>
        <type>SHM</type>
        <segment_size>33554432</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>orchard_nav_udpv4</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>16777216</sendBufferSize>
        <receiveBufferSize>16777216</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="orchard_nav_shm" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>orchard_nav_shm</transport_id>
          <transport_id>orchard_nav_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <sendSocketBufferSize>16777216</sendSocketBufferSize>
        <listenSocketBufferSize>16777216</listenSocketBufferSize>
      </rtps>
    </participant>
  </profiles>
</dds>
