<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS 2.9 profiles of remps (docs/operations.md, docs/wire_format.md).
     remps_shm: one machine, shared memory only (no network traffic at all): an 8 MiB
     segment and 1 MiB messages, so that transition batches of up to ~19 000
     cart-pole transitions are never fragmented (Fast DDS allocates several buffers of
     the message size in every process: 16 MiB messages cost ~150 MB of memory each),
     participant lease 3 s (dead peers are unmatched within ~3 s), intraprocess
     delivery off so that every sample takes the real transport.
     remps_udp: several machines, UDPv4 only, 4 MiB socket buffers. Discovery is
     simple (multicast) unless ROS_DISCOVERY_SERVER=IP:PORT is set, which makes every
     participant a client of that discovery server (fast-discovery-server, package
     fastdds-tools), as on networks without multicast. With --peers HOST,... (secured
     runs: Fast DDS 2.9 cannot secure a discovery server) a participant announces
     itself by unicast to the discovery ports of the first 16 participants of each
     host (maxInitialPeersRange) instead. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <library_settings>
    <intraprocess_delivery>OFF</intraprocess_delivery>
  </library_settings>
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>remps_big_shm</transport_id>
      <type>SHM</type>
      <segment_size>8388608</segment_size>
      <maxMessageSize>1048576</maxMessageSize>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>remps_udp4</transport_id>
      <type>UDPv4</type>
      <sendBufferSize>4194304</sendBufferSize>
      <receiveBufferSize>4194304</receiveBufferSize>
      <maxInitialPeersRange>16</maxInitialPeersRange>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="remps_shm">
    <rtps>
      <useBuiltinTransports>false</useBuiltinTransports>
      <userTransports>
        <transport_id>remps_big_shm</transport_id>
      </userTransports>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>3</sec></leaseDuration>
          <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
  <participant profile_name="remps_udp">
    <rtps>
      <useBuiltinTransports>false</useBuiltinTransports>
      <userTransports>
        <transport_id>remps_udp4</transport_id>
      </userTransports>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>3</sec></leaseDuration>
          <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
  <!-- Parameters and applied configurations: reliable, durable for late joiners,
       only the latest matters. -->
  <data_writer profile_name="remps_latest">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <times><heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <data_reader profile_name="remps_latest">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
  </data_reader>
  <!-- Transition batches: reliable with backpressure (KEEP_ALL, small limits: an actor
       has at most 4 assignments in flight, and the writer's pool keeps max_samples
       serialised batches allocated), kept TRANSIENT_LOCAL to avoid the VOLATILE +
       KEEP_ALL spurious write timeout of 2.9. -->
  <data_writer profile_name="remps_stream">
    <topic>
      <historyQos><kind>KEEP_ALL</kind></historyQos>
      <resourceLimitsQos>
        <max_samples>16</max_samples>
        <max_instances>1</max_instances>
        <max_samples_per_instance>16</max_samples_per_instance>
        <allocated_samples>16</allocated_samples>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>1</sec></max_blocking_time>
      </reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
    <times><heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <data_reader profile_name="remps_stream">
    <topic>
      <historyQos><kind>KEEP_ALL</kind></historyQos>
      <resourceLimitsQos>
        <max_samples>4096</max_samples>
        <max_instances>1</max_instances>
        <max_samples_per_instance>4096</max_samples_per_instance>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
    </qos>
  </data_reader>
  <!-- Transition blocks (one machine, no security; dds_bus.h): the same guarantees
       as remps_stream, delivered by data-sharing. The writer's pool is preallocated
       in shared memory: max_samples + extra_samples blocks of 456 KiB (9 MiB per
       actor); the extra samples let the writer go on while the learner still
       reads the blocks it took last. The reader keeps references into the writers'
       pools, so its own history is not preallocated. -->
  <data_writer profile_name="remps_blocks">
    <topic>
      <historyQos><kind>KEEP_ALL</kind></historyQos>
      <resourceLimitsQos>
        <max_samples>16</max_samples>
        <max_instances>1</max_instances>
        <max_samples_per_instance>16</max_samples_per_instance>
        <allocated_samples>16</allocated_samples>
        <extra_samples>4</extra_samples>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>1</sec></max_blocking_time>
      </reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <times><heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod></times>
    <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="remps_blocks">
    <topic>
      <historyQos><kind>KEEP_ALL</kind></historyQos>
      <resourceLimitsQos>
        <max_samples>4096</max_samples>
        <max_instances>1</max_instances>
        <max_samples_per_instance>4096</max_samples_per_instance>
        <allocated_samples>4</allocated_samples>
      </resourceLimitsQos>
    </topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>AUTOMATIC</kind></data_sharing>
    </qos>
    <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
  </data_reader>
  <!-- Work assignments and status: reliable but never blocking the writer. A dead
       reader (a killed actor) stays matched until its lease expires; with KEEP_ALL its
       missing acknowledgments would fill the writer's history and block the learner.
       Every actor reads every assignment: the depth holds an iteration's burst of one
       assignment per rollout worker (a sample overwritten before a reader took it is
       lost to that reader). -->
  <data_writer profile_name="remps_commands">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>4096</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
    <times><heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod></times>
  </data_writer>
  <data_reader profile_name="remps_commands">
    <topic><historyQos><kind>KEEP_LAST</kind><depth>4096</depth></historyQos></topic>
    <qos>
      <reliability><kind>RELIABLE</kind></reliability>
      <durability><kind>VOLATILE</kind></durability>
    </qos>
  </data_reader>
</profiles>
