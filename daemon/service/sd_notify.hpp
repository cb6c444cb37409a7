#pragma once

#include <cstdint>
#include <string>

#include "rt/time.hpp"

namespace motion::daemon {

/// The systemd notification protocol (sd_notify(3)) through libsystemd. Every call is a no-op
/// when NOTIFY_SOCKET is unset, so motiond behaves the same outside systemd. Not RT-safe: it
/// does a socket send; only the non-RT supervisor calls it.
class SdNotifier {
 public:
  /// Reads NOTIFY_SOCKET and WATCHDOG_USEC (honouring WATCHDOG_PID) once.
  SdNotifier();

  bool enabled() const noexcept { return enabled_; }
  /// WATCHDOG_USEC in ns, or 0 when systemd asked for no watchdog.
  rt::Nanos watchdog_timeout_ns() const noexcept { return watchdog_timeout_ns_; }

  void ready();
  void reloading();
  void stopping();
  void watchdog();
  /// One line shown by `systemctl status`.
  void status(const std::string& line);

  std::uint64_t watchdog_pings() const noexcept { return pings_; }

 private:
  void send(const std::string& message);

  bool enabled_ = false;
  rt::Nanos watchdog_timeout_ns_ = 0;
  std::uint64_t pings_ = 0;
};

}  // namespace motion::daemon
