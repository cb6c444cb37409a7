#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dds/command_types.hpp"
#include "dds/participant.hpp"
#include "dds/telemetry_types.hpp"
#include "rt/event.hpp"

namespace motion::dds {

/// The client side of motiond's topics, for motionctl, tests and tools: reads state, stats and
/// events, sends commands and waits for their replies. Not RT. Callbacks run on Fast DDS's
/// receive threads; they must be quick and thread-safe.
class MotionClient {
 public:
  struct Options {
    bool reliable_state = false;  ///< true to record every batch; false for a glance at status
    int state_depth = 8;
    int event_history = 100;
    std::function<void(const StateSample&)> on_state;
    std::function<void(const rt::Event&)> on_event;
    std::string client_id;        ///< empty = "motionctl-<pid>-<random>"
    bool commands = true;         ///< false: a read-only client, no command writer at all
  };

  MotionClient(Participant& participant, Options options);
  ~MotionClient();
  MotionClient(const MotionClient&) = delete;
  MotionClient& operator=(const MotionClient&) = delete;

  /// Waits until motiond's stats have arrived and, if this client may command, its command
  /// reader is matched. False on timeout.
  bool wait_for_daemon(rt::Nanos timeout);

  /// False if the local permissions forbid writing commands (the writer could not be created).
  bool can_command() const noexcept;

  /// Fills client id, request id and sequence, sends, and waits for the matching reply.
  /// nullopt on timeout or if this client may not command.
  std::optional<Reply> send(CommandRequest request, rt::Nanos timeout);

  std::optional<StatsSample> latest_stats() const;
  std::optional<StateSample> latest_state() const;
  std::vector<rt::Event> events() const;  ///< all received, in arrival order
  std::uint64_t state_batches() const noexcept;
  const std::string& client_id() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace motion::dds
