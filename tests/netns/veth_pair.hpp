#pragma once

#include <memory>
#include <string>

#include "drivers/ethercat/raw_socket_port.hpp"

namespace motion::netns {

/// Two network namespaces joined by one veth pair, made by the constructor and removed by the
/// destructor (deleting a namespace deletes its end of the pair). IPv6 is off on both ends, so
/// nothing but the test's own EtherCAT frames ever crosses the pair. Names carry the process id,
/// so parallel runs never meet, and remove_stale() clears what a killed run left behind.
class VethPair {
 public:
  VethPair();
  ~VethPair();
  VethPair(const VethPair&) = delete;
  VethPair& operator=(const VethPair&) = delete;

  const std::string& master_ns() const noexcept { return master_ns_; }
  const std::string& segment_ns() const noexcept { return segment_ns_; }
  const std::string& master_if() const noexcept { return master_if_; }
  const std::string& segment_if() const noexcept { return segment_if_; }

  /// An AF_PACKET port on the master's end, opened from inside the master's namespace (the socket
  /// stays there; this thread returns to its own namespace).
  std::unique_ptr<drivers::ethercat::RawSocketPort> open_master_port() const;

  /// Removes namespaces of this naming scheme whose process no longer runs.
  static void remove_stale();

 private:
  std::string master_ns_, segment_ns_, master_if_, segment_if_;
};

/// Runs a shell command; throws std::runtime_error with its output when it fails.
void sh(const std::string& command);

}  // namespace motion::netns
