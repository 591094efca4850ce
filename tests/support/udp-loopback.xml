<?xml version="1.0" encoding="UTF-8"?>
<!-- ffsim's loopback profile (services/bus/qos.cpp participant_qos) without the shared-memory transport: every
     sample over UDPv4 on 127.0.0.1. The tsan test preset runs the formation tests with it (FFSIM_TEST_QOS,
     tests/support/test_run.hpp): libfastrtps is not instrumented, so TSan cannot see how its shared-memory
     transport hands a buffer from one thread to another and reports races inside it. Also a way to watch ffsim's
     traffic on `lo` (tcpdump, Wireshark): give it to `ffsim run` as its QoS file. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
 <profiles>
  <transport_descriptors>
   <transport_descriptor>
    <transport_id>loopback-udp</transport_id>
    <type>UDPv4</type>
    <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
    <maxInitialPeersRange>64</maxInitialPeersRange>
   </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="ffsim.participant">
   <rtps>
    <useBuiltinTransports>false</useBuiltinTransports>
    <userTransports><transport_id>loopback-udp</transport_id></userTransports>
    <builtin>
     <discovery_config>
      <leaseDuration><sec>2</sec></leaseDuration>
      <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
     </discovery_config>
     <metatrafficUnicastLocatorList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></metatrafficUnicastLocatorList>
     <initialPeersList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></initialPeersList>
    </builtin>
   </rtps>
  </participant>
 </profiles>
</dds>
