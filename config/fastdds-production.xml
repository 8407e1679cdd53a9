<?xml version="1.0" encoding="UTF-8" ?>
<!-- Production Fast DDS profile for radregd next to a radar feed: shared memory for processes on
     the same host (the ASTERIX bridge, monitors), and UDPv4 restricted to the operations LAN
     interface. EDIT the whitelisted address to the host's operations interface before use; leave
     127.0.0.1 in to keep local tools working. Discovery is plain multicast SPDP on that
     interface; for a routed network, replace it with a discovery server. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>radreg_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>radreg_udp_ops</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
          <!-- <address>10.0.0.10</address>  the operations LAN interface of this host -->
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <!-- 4 MiB receive buffers (the kernel caps them at net.core.rmem_max): the 208 KiB
             default overflows in bursts of a few thousand samples per second. The send buffer
             stays at the default: a 4 MiB one made the round trip 4-5 times slower
             (radreg-bench, 77 -> 363 us p50, on Fast DDS 2.9 over loopback). -->
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="radreg_production" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>radreg_shm</transport_id>
          <transport_id>radreg_udp_ops</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
