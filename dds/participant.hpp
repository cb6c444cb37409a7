#pragma once

#include <memory>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "dds/dds_config.hpp"

namespace motion::dds {

/// The participant QoS of the transport profile (see TransportConfig) and, if enabled, the
/// DDS-Security properties. Builtin transports are always off: only what is named here exists.
/// Throws std::invalid_argument on an empty interface list or a missing security file.
eprosima::fastdds::dds::DomainParticipantQos make_participant_qos(const ParticipantConfig& config);

/// One DomainParticipant with one publisher and one subscriber, torn down in order on
/// destruction. Not RT: construct and use from non-RT threads. Throws std::runtime_error when
/// Fast DDS refuses to create an entity (most often a security file it cannot load).
class Participant {
 public:
  explicit Participant(const ParticipantConfig& config);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The topic `name` of type `type`, registering the type on first use. The participant owns it.
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TypeSupport type);

  eprosima::fastdds::dds::DomainParticipant* get() const noexcept { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const noexcept { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const noexcept { return subscriber_; }
  int domain_id() const noexcept { return domain_id_; }

 private:
  int domain_id_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

/// Turns off Fast DDS's intra-process shortcut so that samples between participants of one
/// process travel over the configured transports, as they would between processes. Tests and
/// the benchmark call it before creating any participant.
void force_inter_process_delivery();

/// Library version string, e.g. "fastdds 2.9.1".
std::string dds_version();

}  // namespace motion::dds
