<?xml version="1.0" encoding="UTF-8" ?>
<!-- Loopback-only Fast DDS profile for tests and the demo: UDPv4 bound to 127.0.0.1, unicast
     discovery through 127.0.0.1, no multicast, no shared memory: nothing leaves the host and
     nothing lingers in /dev/shm. Isolation between parallel runs comes from the domain id. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>radreg_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- unicast discovery finds only this many participants per domain: radregd, the
             simulator, a recorder and monitors fit easily -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <!-- 4 MiB receive buffers (the kernel caps them at net.core.rmem_max): the 208 KiB
             default overflows in bursts of a few thousand samples per second. The send buffer
             stays at the default: a 4 MiB one made the round trip 4-5 times slower
             (radreg-bench, 77 -> 363 us p50, on Fast DDS 2.9 over loopback). -->
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="radreg_loopback" is_default_profile="true">
      <rtps>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <userTransports>
          <transport_id>radreg_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
