#include "dds/participant.hpp"

#include <pthread.h>
#include <time.h>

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

#include "rt/sanitizer.hpp"

#if MOTION_ASAN
// Two findings inside Fast DDS 2.9 (Debian 12), in the programs that use it (this file is in
// each of them); every other check stays on:
// - RTPSReader's destructor frees a member with a sized delete of the wrong type, so ASan reports
//   new-delete-type-mismatch at every reader teardown: that check is off.
// - PKIDH::begin_handshake_reply leaks its OpenSSL objects when it refuses a peer's identity.
//   motiond never calls OpenSSL itself, so leaks allocated inside libcrypto are suppressed.
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
extern "C" const char* __lsan_default_suppressions() { return "leak:libcrypto.so\n"; }
#endif

#if MOTION_TSAN
// Fast DDS's timed mutexes lock with pthread_mutex_clocklock, which ThreadSanitizer 14 does not
// intercept: it would see their unlocks without the locks and lose every order they make. In the
// TSan build this definition stands in for glibc's and takes the lock through
// pthread_mutex_timedlock, which it does intercept, with the deadline moved to CLOCK_REALTIME.
extern "C" int pthread_mutex_clocklock(pthread_mutex_t* __restrict mutex, clockid_t clock,
                                       const timespec* __restrict deadline) noexcept {
  if (clock == CLOCK_REALTIME) return pthread_mutex_timedlock(mutex, deadline);
  timespec now{}, wall{};
  clock_gettime(clock, &now);
  clock_gettime(CLOCK_REALTIME, &wall);
  constexpr long long kNs = 1'000'000'000;
  const long long at = (deadline->tv_sec - now.tv_sec + wall.tv_sec) * kNs + (deadline->tv_nsec - now.tv_nsec + wall.tv_nsec);
  const timespec wall_deadline{static_cast<time_t>(at / kNs), static_cast<long>(at % kNs)};
  return pthread_mutex_timedlock(mutex, &wall_deadline);
}

// Seen that way, two more findings are the library's own and set aside:
// - its discovery (PDP and EDP) takes its own mutexes in both orders: lock-order inversions in
//   reports with a Fast DDS frame are off. None of the reports before this suppression involved
//   a mutex of motiond's.
// - a writer serialises into a pooled payload that an in-process reader has just read from; the
//   pool hands it back through reference counts in uninstrumented code, so TSan sees no order.
// And one of glibc's, reached through the security plugin: two participants' permissions
// parsers (PermissionsParser::parse_validity) convert their dates at once, and glibc's tzset
// replaces its time-zone string under a lock internal to glibc, which TSan cannot see.
extern "C" const char* __tsan_default_suppressions() {
  return "deadlock:libfastrtps.so\n"
         "race:eprosima::fastdds::dds::DataWriterImpl::perform_create_new_change\n"
         "race:tzset_internal\n";
}
#endif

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
