#include "dds/qos.hpp"

namespace motion::dds::qos {

namespace fdds = eprosima::fastdds::dds;

namespace {

template <typename Qos>
void common(Qos& q, fdds::ReliabilityQosPolicyKind reliability, fdds::DurabilityQosPolicyKind durability, int depth) {
  q.reliability().kind = reliability;
  q.durability().kind = durability;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.resource_limits().max_samples = depth;
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples_per_instance = depth;
  q.resource_limits().allocated_samples = depth;
  // Fast DDS would switch bounded types to data-sharing between local participants on its own;
  // that path bypasses the configured transports and, in 2.9, can spin on overwritten
  // keep-last samples. Off: every sample goes through SHM or UDP as configured.
  q.data_sharing().off();
}

fdds::DataWriterQos writer(fdds::ReliabilityQosPolicyKind r, fdds::DurabilityQosPolicyKind d, int depth) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  common(q, r, d, depth);
  // Keep-last never waits for acknowledgements; this bounds any wait for resources so a slow
  // reader costs a refused write (counted), never a stalled publisher thread.
  q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(0, 1'000'000);
  // A sample written just as a reader appears can be dropped by that reader because it has not
  // yet matched the writer; the next heartbeat repairs it. Fast DDS's default period is 3 s,
  // longer than a command's reply timeout; 50 ms keeps the repair well inside it.
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50'000'000);
  return q;
}

fdds::DataReaderQos reader(fdds::ReliabilityQosPolicyKind r, fdds::DurabilityQosPolicyKind d, int depth) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  common(q, r, d, depth);
  return q;
}

}  // namespace

fdds::DataWriterQos state_writer() { return writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 64); }

fdds::DataReaderQos state_reader(bool reliable, int depth) {
  return reader(reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, depth);
}

fdds::DataWriterQos stats_writer() { return writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1); }
fdds::DataReaderQos stats_reader() { return reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1); }

fdds::DataWriterQos events_writer(int history) {
  return writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, history);
}
fdds::DataReaderQos events_reader(int history) {
  return reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, history);
}

fdds::DataWriterQos request_writer(int depth) { return writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, depth); }
fdds::DataReaderQos request_reader(int depth) { return reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, depth); }

fdds::DataWriterQos reply_writer(int depth) {
  return writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, depth);
}
fdds::DataReaderQos reply_reader(int depth) {
  return reader(fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, depth);
}

fdds::DataWriterQos joint_states_writer() { return writer(fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 10); }

}  // namespace motion::dds::qos
