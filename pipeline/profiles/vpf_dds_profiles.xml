<?xml version="1.0" encoding="UTF-8"?>
<!--
  vpf DDS profiles: the one place where transports and QoS are set. Code selects
  profiles by name (pipeline/topics.h maps each topic to a traffic class).

  Participants
    vpf_local    (default) shared memory only: no byte leaves this host, and no
                 discovery goes out of the network interface.
    vpf_network  opt-in (VPF_DDS_PROFILE=vpf_network or dds-profile vpf_network): UDPv4 on
                 every interface plus shared memory, for a robot PC and training
                 hosts on one network.

  Traffic classes (writer / reader profile pairs)
    stream   observations, actions, step results, robot states: training data,
             RELIABLE + KEEP_ALL, lossless. Tuned by measurement here: a 64 MB
             segment and a 1024-deep port queue, heartbeats every 10 ms and no NACK
             delays (without these, lossless delivery ran at 3-9 k obs/s, not 40 k+).
             Data-sharing is OFF: out of the box (AUTOMATIC) it lost samples under load,
             and even the fixed variant below lost wake-ups with several readers.
    batch_stream  vpf/observation_batch: the stream class, 32 deep (8 observations a sample).
    image_stream  opt-in data-sharing variant of stream (see below).
    event    episode begin/end, trainer status: RELIABLE, TRANSIENT_LOCAL, so a
             late joiner (monitor, recorder) still gets the recent history.
    command  env commands: RELIABLE, KEEP_ALL.
    monitor  readers only: BEST_EFFORT, so watching never throttles training.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>vpf_shm</transport_id>
        <type>SHM</type>
        <segment_size>67108864</segment_size>
        <port_queue_capacity>1024</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>vpf_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="vpf_local" is_default_profile="true">
      <rtps>
        <name>vpf</name>
        <userTransports>
          <transport_id>vpf_shm</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="vpf_network">
      <rtps>
        <name>vpf</name>
        <userTransports>
          <transport_id>vpf_shm</transport_id>
          <transport_id>vpf_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <data_writer profile_name="vpf_stream_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <allocated_samples>256</allocated_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
        <nackSupressionDuration><sec>0</sec><nanosec>0</nanosec></nackSupressionDuration>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- A lock-step driver's actions (vpf train ppo, vpf eval): the stream writer but KEEP_LAST.
         A reliable KEEP_ALL writer waits for every matched reader, and a killed env's reader
         stays matched until its participant's lease runs out (20 s): after 256 actions the
         whole trainer stood still. Lock-step needs no history (each env has one action in
         flight, resent when unanswered), so the oldest action may go; 256 deep, so that a
         live env never misses its own. Readers and the recorder see the same topic. -->
    <data_writer profile_name="vpf_lockstep_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <allocated_samples>256</allocated_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
        <nackSupressionDuration><sec>0</sec><nanosec>0</nanosec></nackSupressionDuration>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="vpf_stream_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <allocated_samples>256</allocated_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <initialAcknackDelay><sec>0</sec><nanosec>0</nanosec></initialAcknackDelay>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- batch_stream: the stream class for vpf/observation_batch (8 observations, 99 KB a
         sample). 32 deep holds as many observations in flight as the stream's 256, in an
         eighth of the samples; 256 of these would preallocate 25 MB per reader and writer. -->
    <data_writer profile_name="vpf_batch_stream_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>32</max_samples>
          <allocated_samples>32</allocated_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>32</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
        <nackSupressionDuration><sec>0</sec><nanosec>0</nanosec></nackSupressionDuration>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="vpf_batch_stream_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>32</max_samples>
          <allocated_samples>32</allocated_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>32</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <initialAcknackDelay><sec>0</sec><nanosec>0</nanosec></initialAcknackDelay>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="vpf_event_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <!-- Heartbeats every 100 ms (Fast DDS's default is 3 s): a writer that waits for its
           readers' acknowledgements (a CLOSE sent, an env flushing its last END before it
           exits) waits ~0.1 s instead of ~3 s. These topics carry a few samples a second. -->
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>

    <data_reader profile_name="vpf_event_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <data_writer profile_name="vpf_command_writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <!-- Heartbeats every 10 ms (Fast DDS's default is 3 s): a writer that waits for its
           readers' acknowledgements (a CLOSE sent before vpf eval ends) waits ~10 ms, not
           ~3 s. Heartbeats go out only while a sample is unacknowledged, and commands are a
           few a second, so it costs nothing in between. -->
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>

    <data_reader profile_name="vpf_command_reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>

    <data_reader profile_name="vpf_monitor_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- image_stream: data-sharing variant of the stream class, OPT-IN (not used by any
         topic). Measured here: extra_samples >= max_samples + 1 keeps a slot
         a reader acknowledged inside take() from being reused while it copies. It doubles
         throughput here (27 k vs 13 k obs/s, latency 0.2 ms instead of ms) and passed 20 000-
         sample runs with one reader, BUT with two data-sharing readers in one process (two
         domains) the last 1-9 samples of an episode were never delivered in 4 of 6 runs
         (the writer then timed out waiting for acknowledgements, heartbeat 10 ms or not):
         Fast DDS 2.9's data-sharing notification loses a wake-up. Zero loss comes first, so
         vpf/observation uses the stream class; bench/observation_delivery measures both. -->
    <data_writer profile_name="vpf_image_stream_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <allocated_samples>64</allocated_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
          <extra_samples>65</extra_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
        <nackSupressionDuration><sec>0</sec><nanosec>0</nanosec></nackSupressionDuration>
      </times>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="vpf_image_stream_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <allocated_samples>64</allocated_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <!-- Out-of-the-box Fast DDS QoS for a reliable stream, kept as the benchmark's baseline. -->
    <data_writer profile_name="vpf_baseline_writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
    </data_writer>
    <data_reader profile_name="vpf_baseline_reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
    </data_reader>
  </profiles>
</dds>
