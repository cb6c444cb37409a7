#include "daemon/service/sd_notify.hpp"

#include <systemd/sd-daemon.h>

#include <cstdlib>

#include <spdlog/spdlog.h>

namespace motion::daemon {

SdNotifier::SdNotifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  enabled_ = socket != nullptr && *socket != '\0';
  std::uint64_t usec = 0;
  // 0 unset = keep WATCHDOG_USEC in the environment for nothing else; > 0 means enabled for us.
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_timeout_ns_ = static_cast<rt::Nanos>(usec) * rt::kNanosPerMicro;
}

void SdNotifier::send(const std::string& message) {
  if (!enabled_) return;
  const int r = sd_notify(0, message.c_str());
  if (r < 0) spdlog::warn("sd_notify({}) failed: error {}", message.substr(0, message.find('\n')), -r);
}

void SdNotifier::ready() { send("READY=1"); }
void SdNotifier::reloading() { send("RELOADING=1"); }
void SdNotifier::stopping() { send("STOPPING=1"); }

void SdNotifier::watchdog() {
  ++pings_;
  send("WATCHDOG=1");
}

void SdNotifier::status(const std::string& line) { send("STATUS=" + line); }

}  // namespace motion::daemon
