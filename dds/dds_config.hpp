#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rt/time.hpp"

namespace motion::dds {

/// Where DDS traffic may go. The default keeps everything on this machine: shared memory plus
/// UDPv4 bound to 127.0.0.1, 127.0.0.1 as the only initial peer, no multicast. A deployment
/// names its real interfaces and peers here; tests never change these fields.
struct TransportConfig {
  bool shared_memory = true;
  std::vector<std::string> udp_interfaces{"127.0.0.1"};  ///< UDPv4 whitelist and unicast locators
  std::vector<std::string> initial_peers{"127.0.0.1"};   ///< unicast discovery targets
  std::uint32_t initial_peer_range = 32;                 ///< participant ids probed per peer
};

/// DDS-Security, with the plugins of the specification: PKI-DH authentication, access control
/// with signed governance and permissions, AES-GCM cryptography. Paths are plain files.
struct SecurityConfig {
  bool enabled = false;
  std::string ca_certificate;      ///< identity CA (PEM), also the permissions CA
  std::string certificate;         ///< this participant's identity certificate (PEM)
  std::string private_key;         ///< its private key (PEM)
  std::string governance;          ///< signed governance document (S/MIME, .p7s)
  std::string permissions;         ///< this participant's signed permissions (S/MIME, .p7s)

  /// The layout tools/make-test-pki.sh writes: ca.pem, NAME.pem, NAME.key, governance.p7s,
  /// permissions_NAME.p7s in `dir`.
  static SecurityConfig from_pki_dir(const std::string& dir, const std::string& identity);
};

struct ParticipantConfig {
  int domain_id = 0;
  std::string name = "motiond";
  TransportConfig transport;
  SecurityConfig security;
};

/// What the telemetry publisher sends and how often.
struct TelemetryConfig {
  int state_decimation = 1;            ///< put every Nth cycle into motiond/state
  int state_batch = 10;                ///< cycles per motiond/state message (1..100)
  double joint_states_rate_hz = 100.0; ///< rt/joint_states; 0 = off
  double stats_rate_hz = 1.0;          ///< motiond/stats
  int event_history = 100;             ///< events kept for late joiners (transient-local)
  std::string frame_id;                ///< JointState header frame_id
};

/// How much command traffic is held before it is processed; a flood overwrites the oldest.
struct CommandConfig {
  int history = 32;                    ///< command samples held by the reader
  int max_clients = 64;                ///< clients whose sequence numbers are remembered
};

/// Topic names. motiond's own under `motiond/`, the ROS 2 one with ROS 2's `rt/` prefix.
namespace topic {
inline constexpr const char* kState = "motiond/state";
inline constexpr const char* kStats = "motiond/stats";
inline constexpr const char* kEvents = "motiond/events";
inline constexpr const char* kCommand = "motiond/command";
inline constexpr const char* kReply = "motiond/reply";
inline constexpr const char* kJointStates = "rt/joint_states";
}  // namespace topic

}  // namespace motion::dds
