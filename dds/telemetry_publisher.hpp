#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dds/dds_config.hpp"
#include "dds/participant.hpp"
#include "dds/telemetry_types.hpp"
#include "rt/event.hpp"

namespace motion::dds {

/// Publishes motiond/state, motiond/stats, motiond/events and rt/joint_states from plain values.
///
/// Not RT. Call every method from one thread: the daemon's publisher thread, which drains the
/// RT queues and hands each value here. Nothing here waits on a subscriber: a write Fast DDS
/// refuses is counted (PublisherCounters, and in motiond/stats) and the value is dropped.
class TelemetryPublisher {
 public:
  /// `axis_names` in group order; `period_ns` the cycle period T. Throws std::runtime_error if
  /// a writer cannot be created, std::invalid_argument on a bad TelemetryConfig.
  TelemetryPublisher(Participant& participant, const TelemetryConfig& config, std::vector<std::string> axis_names,
                     rt::Nanos period_ns);
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  /// One cycle, in cycle order. Every `state_decimation`-th goes into the current batch, which
  /// is written when it holds `state_batch` cycles; rt/joint_states is written when its period
  /// has passed on the t_k time line. A jump in `cycle` is counted as dropped cycles.
  void publish_cycle(const CycleTelemetry& cycle);

  /// Writes a partly filled batch now (on shutdown, or when the loop stops).
  void flush();

  /// One event, written at once (reliable, transient-local).
  void publish_event(const rt::Event& event);

  /// True once per 1/stats_rate_hz of `now` (CLOCK_MONOTONIC); then call publish_stats.
  bool stats_due(rt::Nanos now) noexcept;

  /// motiond/stats: the daemon's report plus this publisher's and the command side's counters.
  void publish_stats(const StatsReport& report, const CommandCounters& commands);

  /// Safe from any thread: the counters as the last publishing call left them.
  PublisherCounters counters() const noexcept;

  /// Readers currently matched on motiond/state (for logs and tests).
  int state_readers() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace motion::dds
