#include "dds/telemetry_publisher.hpp"

#include <time.h>

#include <cmath>
#include <mutex>
#include <stdexcept>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include "dds/qos.hpp"
#include "dds/wire_conversion.hpp"
#include "joint_statePubSubTypes.h"
#include "motiondPubSubTypes.h"

namespace motion::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

rt::Nanos clock_ns(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<rt::Nanos>(ts.tv_sec) * rt::kNanosPerSecond + ts.tv_nsec;
}

fdds::DataWriter* make_writer(Participant& p, const char* name, fdds::TypeSupport type, const fdds::DataWriterQos& qos) {
  fdds::DataWriter* w = p.publisher()->create_datawriter(p.topic(name, type), qos);
  if (w == nullptr) throw std::runtime_error(std::string("dds: cannot create writer for ") + name);
  return w;
}

}  // namespace

struct TelemetryPublisher::Impl {
  Participant& participant;
  TelemetryConfig config;
  std::vector<std::string> axis_names;
  rt::Nanos period;
  fdds::DataWriter* state = nullptr;
  fdds::DataWriter* stats = nullptr;
  fdds::DataWriter* events = nullptr;
  fdds::DataWriter* joint_states = nullptr;

  msg::StateBatch batch;
  msg::CycleSample scratch;
  sensor_msgs::msg::dds_::JointState_ joint_state;
  PublisherCounters counters;  // the publishing thread's own
  // A copy for any other thread (counters()), renewed when a publishing call returns.
  mutable std::mutex shared_mutex;
  PublisherCounters shared;
  struct ShareOnExit {
    Impl& m;
    ~ShareOnExit() {
      const std::lock_guard<std::mutex> lock(m.shared_mutex);
      m.shared = m.counters;
    }
  };
  bool have_last_cycle = false;
  std::uint64_t last_cycle = 0;
  std::uint64_t decimation_phase = 0;
  rt::Nanos joint_state_interval = 0;
  rt::Nanos next_joint_state = 0;
  rt::Nanos stats_interval = 0;
  rt::Nanos next_stats = 0;
  // JointState stamps are wall-clock time, as ROS 2 tools expect; t_k is CLOCK_MONOTONIC, so
  // one offset measured at start maps one onto the other.
  rt::Nanos realtime_offset = 0;

  Impl(Participant& p, const TelemetryConfig& c, std::vector<std::string> names, rt::Nanos period_ns)
      : participant(p), config(c), axis_names(std::move(names)), period(period_ns) {
    if (config.state_decimation < 1) throw std::invalid_argument("telemetry: state_decimation must be >= 1");
    if (config.state_batch < 1 || config.state_batch > 100) throw std::invalid_argument("telemetry: state_batch must be 1..100");
    if (!(config.joint_states_rate_hz >= 0.0) || !std::isfinite(config.joint_states_rate_hz)) {
      throw std::invalid_argument("telemetry: joint_states_rate_hz must be finite and >= 0");
    }
    if (!(config.stats_rate_hz > 0.0) || !std::isfinite(config.stats_rate_hz)) {
      throw std::invalid_argument("telemetry: stats_rate_hz must be finite and > 0");
    }
    if (config.event_history < 1) throw std::invalid_argument("telemetry: event_history must be >= 1");
    if (axis_names.size() > kMaxAxes) throw std::invalid_argument("telemetry: more than 8 axes");

    state = make_writer(p, topic::kState, fdds::TypeSupport(new msg::StateBatchPubSubType()), qos::state_writer());
    stats = make_writer(p, topic::kStats, fdds::TypeSupport(new msg::StatsPubSubType()), qos::stats_writer());
    events = make_writer(p, topic::kEvents, fdds::TypeSupport(new msg::EventPubSubType()), qos::events_writer(config.event_history));
    if (config.joint_states_rate_hz > 0.0) {
      joint_states = make_writer(p, topic::kJointStates, fdds::TypeSupport(new sensor_msgs::msg::dds_::JointState_PubSubType()),
                                 qos::joint_states_writer());
      joint_state_interval = rt::from_seconds(1.0 / config.joint_states_rate_hz);
    }
    stats_interval = rt::from_seconds(1.0 / config.stats_rate_hz);

    for (const auto& n : axis_names) batch.axis_names().push_back(n);
    batch.period_ns(period);
    batch.samples().reserve(static_cast<std::size_t>(config.state_batch));
    joint_state.name_(axis_names);
    joint_state.header_().frame_id_(config.frame_id);
    realtime_offset = clock_ns(CLOCK_REALTIME) - clock_ns(CLOCK_MONOTONIC);
  }

  void write_batch() {
    if (batch.samples().empty()) return;
    batch.batch_sequence(counters.state_batches + counters.state_write_drops);
    batch.dropped_cycles(counters.cycle_gaps);
    if (state->write(&batch)) {
      ++counters.state_batches;
    } else {
      ++counters.state_write_drops;
    }
    batch.samples().clear();
  }

  void write_joint_state(const CycleTelemetry& c) {
    const std::size_t n = std::min<std::size_t>(c.axis_count, axis_names.size());
    auto& js = joint_state;
    const rt::Nanos stamp = c.t_k + realtime_offset;
    js.header_().stamp_().sec_(static_cast<std::int32_t>(stamp / rt::kNanosPerSecond));
    js.header_().stamp_().nanosec_(static_cast<std::uint32_t>(stamp % rt::kNanosPerSecond));
    js.position_().resize(n);
    js.velocity_().resize(n);
    js.effort_().resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      js.position_()[i] = c.axes[i].position_rad;
      js.velocity_()[i] = c.axes[i].velocity_rad_s;
      js.effort_()[i] = c.axes[i].torque_nm;
    }
    if (joint_states->write(&js)) {
      ++counters.joint_states;
    } else {
      ++counters.joint_state_write_drops;
    }
  }
};

TelemetryPublisher::TelemetryPublisher(Participant& participant, const TelemetryConfig& config,
                                       std::vector<std::string> axis_names, rt::Nanos period_ns)
    : impl_(std::make_unique<Impl>(participant, config, std::move(axis_names), period_ns)) {}

TelemetryPublisher::~TelemetryPublisher() {
  flush();
  auto* pub = impl_->participant.publisher();
  for (auto* w : {impl_->state, impl_->stats, impl_->events, impl_->joint_states}) {
    if (w != nullptr) pub->delete_datawriter(w);
  }
}

void TelemetryPublisher::publish_cycle(const CycleTelemetry& cycle) {
  Impl& m = *impl_;
  const Impl::ShareOnExit share{m};
  ++m.counters.cycles_seen;
  if (m.have_last_cycle && cycle.cycle > m.last_cycle + 1) m.counters.cycle_gaps += cycle.cycle - m.last_cycle - 1;
  m.have_last_cycle = true;
  m.last_cycle = cycle.cycle;
  m.batch.group_state(static_cast<std::uint8_t>(cycle.group_state));

  if (m.decimation_phase++ % static_cast<std::uint64_t>(m.config.state_decimation) == 0) {
    to_wire(cycle, m.scratch);
    m.batch.samples().push_back(m.scratch);
    if (m.batch.samples().size() >= static_cast<std::size_t>(m.config.state_batch)) m.write_batch();
  }

  if (m.joint_states != nullptr && cycle.t_k >= m.next_joint_state) {
    m.write_joint_state(cycle);
    // Stay on the grid of the rate; after a stall, restart from now instead of bursting.
    m.next_joint_state += m.joint_state_interval;
    if (m.next_joint_state <= cycle.t_k) m.next_joint_state = cycle.t_k + m.joint_state_interval;
  }
}

void TelemetryPublisher::flush() {
  const Impl::ShareOnExit share{*impl_};
  impl_->write_batch();
}

void TelemetryPublisher::publish_event(const rt::Event& event) {
  const Impl::ShareOnExit share{*impl_};
  msg::Event wire = to_wire(event);
  if (impl_->events->write(&wire)) {
    ++impl_->counters.events;
  } else {
    ++impl_->counters.event_write_drops;
  }
}

bool TelemetryPublisher::stats_due(rt::Nanos now) noexcept {
  Impl& m = *impl_;
  if (now < m.next_stats) return false;
  m.next_stats = (m.next_stats == 0 || now - m.next_stats > m.stats_interval) ? now + m.stats_interval
                                                                              : m.next_stats + m.stats_interval;
  return true;
}

void TelemetryPublisher::publish_stats(const StatsReport& report, const CommandCounters& commands) {
  Impl& m = *impl_;
  const Impl::ShareOnExit share{m};
  msg::Stats s;
  s.stamp_ns(report.stamp);
  s.period_ns(report.period != 0 ? report.period : m.period);
  s.cycles(report.loop.cycles);
  s.overruns(report.loop.overruns);
  s.max_consecutive_overruns(report.loop.max_consecutive_overruns);
  s.skipped_cycles(report.loop.skipped_cycles);
  s.wake_latency(to_wire(report.loop.wake_latency));
  s.compute(to_wire(report.loop.compute));
  for (const auto& h : report.loop.phase) s.phases().push_back(to_wire(h));
  // The daemon's queue counts plus any gap seen here: a cycle the RT side dropped shows up in
  // one, the other, or both, and is never hidden.
  s.state_queue_drops(std::max(report.drops.state, m.counters.cycle_gaps));
  s.event_queue_drops(report.drops.event);
  s.command_queue_drops(report.drops.command);
  s.state_write_drops(m.counters.state_write_drops);
  s.event_write_drops(m.counters.event_write_drops);
  s.commands_received(commands.received);
  s.commands_rejected(commands.rejected);
  s.commands_lost(commands.lost);
  s.config_hash(report.config_hash.substr(0, 64));
  s.motiond_version(report.version.substr(0, 32));
  s.dds_version(dds_version().substr(0, 32));
  s.law(report.law.substr(0, 32));
  s.group_state(static_cast<std::uint8_t>(report.group_state));
  for (const auto& n : m.axis_names) s.axis_names().push_back(n);
  for (std::size_t i = 0; i < report.gains.size() && i < kMaxAxes; ++i) {
    msg::AxisGains g;
    g.kp(report.gains[i].kp);
    g.ki(report.gains[i].ki);
    g.kd(report.gains[i].kd);
    g.kaw(report.gains[i].kaw);
    s.gains().push_back(g);
  }
  for (std::size_t i = 0; i < report.buses.size() && i < kMaxAxes; ++i) s.buses().push_back(to_wire(report.buses[i]));
  s.identification(to_wire(report.identification));
  if (m.stats->write(&s)) ++m.counters.stats;
}

PublisherCounters TelemetryPublisher::counters() const noexcept {
  const std::lock_guard<std::mutex> lock(impl_->shared_mutex);
  return impl_->shared;
}

int TelemetryPublisher::state_readers() const {
  fdds::PublicationMatchedStatus status;
  impl_->state->get_publication_matched_status(status);
  return status.current_count;
}

}  // namespace motion::dds
