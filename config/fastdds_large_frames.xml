<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profile for full camera frames on one host.
  Fast DDS's default shared-memory segment is 512 KiB; a 640x480 rgb8 frame is 900 KiB, so most
  frames sent to a best-effort (sensor-data QoS) subscriber are lost. This profile gives the
  shared-memory transport a 32 MiB segment and keeps UDPv4 for other hosts.
  Use: export FASTRTPS_DEFAULT_PROFILES_FILE=<share>/c2f_pose_ros/config/fastdds_large_frames.xml
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>c2f_shm_32mib</transport_id>
        <type>SHM</type>
        <segment_size>33554432</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>c2f_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="c2f_large_frames" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>c2f_shm_32mib</transport_id>
          <transport_id>c2f_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
