#include "dds/participant.hpp"

#include <fstream>
#include <stdexcept>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/config.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

namespace motion::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

rtps::Locator_t udp_locator(const std::string& address) {
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  if (!rtps::IPLocator::setIPv4(locator, address)) {
    throw std::invalid_argument("dds: not an IPv4 address: '" + address + "'");
  }
  // Port 0: Fast DDS substitutes the well-known RTPS port of the domain and participant.
  locator.port = 0;
  return locator;
}

std::string file_uri(const std::string& path, const char* what) {
  if (path.empty()) throw std::invalid_argument(std::string("dds security: no ") + what + " file given");
  if (!std::ifstream(path).good()) {
    throw std::invalid_argument(std::string("dds security: cannot read ") + what + " '" + path + "'");
  }
  // Fast DDS takes only file:// URIs for the access-control documents.
  return "file://" + path;
}

void add_security(const SecurityConfig& sec, rtps::PropertyPolicy& properties) {
  auto& p = properties.properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(sec.ca_certificate, "CA certificate"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(sec.certificate, "certificate"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file_uri(sec.private_key, "private key"));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                 file_uri(sec.ca_certificate, "permissions CA certificate"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file_uri(sec.governance, "governance"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", file_uri(sec.permissions, "permissions"));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

SecurityConfig SecurityConfig::from_pki_dir(const std::string& dir, const std::string& identity) {
  SecurityConfig sec;
  sec.enabled = true;
  sec.ca_certificate = dir + "/ca.pem";
  sec.certificate = dir + "/" + identity + ".pem";
  sec.private_key = dir + "/" + identity + ".key";
  sec.governance = dir + "/governance.p7s";
  sec.permissions = dir + "/permissions_" + identity + ".p7s";
  return sec;
}

fdds::DomainParticipantQos make_participant_qos(const ParticipantConfig& config) {
  const TransportConfig& tc = config.transport;
  if (tc.udp_interfaces.empty()) throw std::invalid_argument("dds: no UDP interface configured");

  fdds::DomainParticipantQos qos;
  qos.name(config.name);
  qos.transport().use_builtin_transports = false;
  if (tc.shared_memory) {
    qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  }
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = tc.udp_interfaces;
  udp->maxInitialPeersRange = tc.initial_peer_range;
  qos.transport().user_transports.push_back(udp);

  auto& builtin = qos.wire_protocol().builtin;
  // Explicit unicast metatraffic locators and an empty multicast list: Fast DDS then opens no
  // multicast socket and discovers through the initial peers alone.
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.clear();
  for (const auto& address : tc.udp_interfaces) builtin.metatrafficUnicastLocatorList.push_back(udp_locator(address));
  builtin.initialPeersList.clear();
  for (const auto& peer : tc.initial_peers) builtin.initialPeersList.push_back(udp_locator(peer));
  qos.wire_protocol().default_multicast_locator_list.clear();

  if (config.security.enabled) add_security(config.security, qos.properties());
  return qos;
}

Participant::Participant(const ParticipantConfig& config) : domain_id_(config.domain_id) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant(config.domain_id, make_participant_qos(config));
  if (participant_ == nullptr) {
    throw std::runtime_error("dds: cannot create participant '" + config.name + "' on domain " +
                             std::to_string(config.domain_id) +
                             (config.security.enabled ? " (check the security files)" : ""));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("dds: cannot create publisher/subscriber");
  }
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(const std::string& name, fdds::TypeSupport type) {
  if (auto* existing = dynamic_cast<fdds::Topic*>(participant_->lookup_topicdescription(name))) return existing;
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty() && type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("dds: cannot register type " + type_name);
  }
  fdds::Topic* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("dds: cannot create topic " + name);
  return t;
}

void force_inter_process_delivery() {
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

std::string dds_version() { return std::string("fastdds ") + FASTRTPS_VERSION_STR; }

}  // namespace motion::dds
