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
///
/// Wiring, in the daemon's non-RT set-up and publisher thread:
///
///   MotiondDdsSetup setup;                    // from Config: domain, transport, security,
///   setup.validation.axes = {...};            //   rates, axis names + limits in group order
///   rt::SpscQueue<Command, 16> commands;      // worker thread → RT cycle
///   MotiondDds dds(setup, [&](const Command& c) { return commands.try_push(c); },
///                  [&](const CommandRequest& q, const Reply& r) { log(q, r); });
///   // publisher thread loop:
///   while (state_ring.try_pop(cycle)) dds.publish_cycle(cycle);
///   while (event_ring.try_pop(event)) dds.publish_event(event);
///   if (dds.stats_due(now)) dds.publish_stats(report);   // report copied from a LatestValue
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
