#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dds/command_server.hpp"
#include "dds/dds_config.hpp"
#include "dds/participant.hpp"
#include "dds/telemetry_publisher.hpp"

namespace motion::dds {

/// Everything motiond's DDS side needs, as plain values the daemon derives from its Config.
struct MotiondDdsSetup {
  ParticipantConfig participant;
  TelemetryConfig telemetry;
  CommandConfig commands;
  rt::Nanos period_ns = rt::kNanosPerMilli;
  ValidationContext validation;  ///< axes (names + limits, group order), laws, initial state
};

/// motiond's whole DDS side in one object: the participant, the telemetry publisher and the
/// command server. Construct it outside RT before the loop starts (throws on a bad setup or
/// when Fast DDS refuses, e.g. unreadable security files).
///
/// Threads:
///  - publish_cycle / publish_event / stats_due / publish_stats / flush: one non-RT publisher
///    thread of the daemon that drains the RT queues;
///  - the command handler: this object's own worker thread (the single producer of the
///    daemon's command queue into the cycle);
///  - counters(): any thread.
class MotiondDds {
 public:
  MotiondDds(const MotiondDdsSetup& setup, CommandServer::Handler handler, CommandServer::ReplyObserver observer = {});
  ~MotiondDds();

  /// Also keeps command validation on the group state of the latest cycle.
  void publish_cycle(const CycleTelemetry& cycle);
  void publish_event(const rt::Event& event);
  bool stats_due(rt::Nanos now) noexcept;
  /// Adds the command counters to the report's and publishes motiond/stats.
  void publish_stats(const StatsReport& report);
  void flush();

  PublisherCounters publisher_counters() const noexcept;
  CommandCounters command_counters() const noexcept;
  /// Readers matched on motiond/state (for logs: "recorder attached").
  int state_readers() const { return publisher_->state_readers(); }
  CommandServer& commands() noexcept { return *commands_; }
  Participant& participant() noexcept { return *participant_; }

 private:
  std::unique_ptr<Participant> participant_;
  std::unique_ptr<TelemetryPublisher> publisher_;
  std::unique_ptr<CommandServer> commands_;
  GroupState last_state_;
};

}  // namespace motion::dds
