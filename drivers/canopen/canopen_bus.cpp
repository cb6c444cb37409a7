#include "drivers/canopen/canopen_bus.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "drivers/canopen/can_error.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/canopen/sdo_channel.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "drivers/cia402/operating_mode.hpp"
#include "rt/clock.hpp"

namespace motion::drivers::canopen {
namespace {

constexpr std::size_t kMaxFramesPerReceive = 512;  // bounds the cycle's work on a flooded bus

std::string where(const CanOpenBusParams& p, const CanOpenAxisParams& a) {
  const std::string o = a.origin.empty() ? "bus " + p.name : a.origin;
  return o + ": axis '" + a.name + "' (node " + std::to_string(a.node_id) + ")";
}

std::uint16_t to_ms(rt::Nanos ns) {
  return static_cast<std::uint16_t>(std::clamp<rt::Nanos>(ns / rt::kNanosPerMilli, 0, 65535));
}

}  // namespace

BusLoadInput CanOpenBus::load_input(const CanOpenBusParams& params) {
  BusLoadInput in;
  in.bitrate_bps = params.bitrate_bps;
  in.cycle_ns = params.period_ns;
  in.master_heartbeat_ns = params.master_heartbeat_ns;
  for (const auto& a : params.axes) {
    AxisTraffic t;
    for (const auto& r : a.rpdos) t.rpdo_bytes.push_back(PdoMap::compile(r.objects, true, r.origin).length());
    for (const auto& r : a.tpdos) t.tpdo_bytes.push_back(PdoMap::compile(r.objects, false, r.origin).length());
    t.heartbeat_period_ns = a.heartbeat_producer_ns;
    in.axes.push_back(t);
  }
  return in;
}

CanOpenBus::CanOpenBus(const CanOpenBusParams& params, std::unique_ptr<CanPort> port)
    : params_(params), port_(std::move(port)), master_heartbeat_(params.master_heartbeat_ns) {
  if (!port_) throw std::invalid_argument("canopen bus " + params.name + ": no CAN port");
  if (params.axes.empty() || params.axes.size() > kMaxAxes) {
    throw std::invalid_argument("canopen bus " + params.name + ": 1 to " + std::to_string(kMaxAxes) +
                                " axes per bus, got " + std::to_string(params.axes.size()));
  }
  if (params.period_ns <= 0) throw std::invalid_argument("canopen bus " + params.name + ": period must be > 0");
  if (params.master_node_id == 0 || params.master_node_id > 127) {
    throw std::invalid_argument("canopen bus " + params.name + ": master node id must be 1–127");
  }
  std::set<int> ids;
  axis_count_ = params.axes.size();
  for (std::size_t i = 0; i < axis_count_; ++i) {
    const CanOpenAxisParams& a = params.axes[i];
    const std::string w = where(params, a);
    if (a.node_id == 0 || a.node_id > 127) throw std::invalid_argument(w + ": node id must be 1–127");
    if (a.node_id == params.master_node_id) throw std::invalid_argument(w + ": node id is the master's");
    if (!ids.insert(a.node_id).second) throw std::invalid_argument(w + ": node id used twice");
    if (a.rpdos.empty() || a.tpdos.empty()) throw std::invalid_argument(w + ": needs at least one RPDO and one TPDO");
    if (a.abort_connection_option < 0 || a.abort_connection_option > 3) {
      throw std::invalid_argument(w + ": abort connection option (6007h) must be 0–3");
    }
    if (a.heartbeat_producer_ns <= 0 || a.heartbeat_consumer_ns <= a.heartbeat_producer_ns) {
      throw std::invalid_argument(w + ": heartbeat consumer time must exceed the producer time (> 0)");
    }
    try {
      a.scaling.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(w + ": " + e.what());
    }
    Axis& ax = axes_[i];
    ax.node = a.node_id;
    ax.scaling = a.scaling;
    std::vector<PdoMap> rx, tx;
    for (const auto& r : a.rpdos) rx.push_back(PdoMap::compile(r.objects, true, r.origin.empty() ? w : r.origin));
    for (const auto& t : a.tpdos) tx.push_back(PdoMap::compile(t.objects, false, t.origin.empty() ? w : t.origin));
    check_mapping_for_mode(rx, tx, a.mode, w);
    ax.rpdo_count = static_cast<std::uint8_t>(rx.size());
    ax.tpdo_count = static_cast<std::uint8_t>(tx.size());
    for (std::size_t n = 0; n < rx.size(); ++n) ax.rpdo[n] = rx[n];
    for (std::size_t n = 0; n < tx.size(); ++n) {
      ax.tpdo[n] = tx[n];
      if (tx[n].contains(PdoField::kTimestamp)) ax.timestamp_tpdo = static_cast<int>(n);
      ax.torque_mapped = ax.torque_mapped || tx[n].contains(PdoField::kTorqueActual);
      routes_[cob::tpdo(static_cast<int>(n), a.node_id)] = {Kind::kTpdo, static_cast<std::uint8_t>(i),
                                                            static_cast<std::uint8_t>(n)};
    }
    ax.tpdo_all_mask = static_cast<std::uint8_t>((1u << tx.size()) - 1u);
    routes_[cob::kEmcy + a.node_id] = {Kind::kEmcy, static_cast<std::uint8_t>(i), 0};
    routes_[cob::kHeartbeat + a.node_id] = {Kind::kHeartbeat, static_cast<std::uint8_t>(i), 0};
    ax.heartbeat = HeartbeatConsumer(a.node_id, a.heartbeat_consumer_ns);
  }
  const BusLoadInput in = load_input(params);
  load_ = estimate_bus_load(in, params.bus_load_limit);
  try {
    check_bus_load(in, params.bus_load_limit);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("canopen bus " + params.name + ": " + e.what());
  }
}

void CanOpenBus::configure_node(std::size_t i) {
  const CanOpenAxisParams& a = params_.axes[i];
  const Axis& ax = axes_[i];
  SdoChannel sdo(*port_, params_.sdo_timeout_ns);
  const std::uint8_t n = ax.node;
  const auto idx = [](int base, std::size_t k) { return static_cast<std::uint16_t>(base + static_cast<int>(k)); };
  try {
    for (std::size_t k = 0; k < 4; ++k) {
      const std::uint32_t rcob = cob::rpdo(static_cast<int>(k), n);
      const std::uint32_t tcob = cob::tpdo(static_cast<int>(k), n);
      // A PDO's mapping may only change while it is invalid (COB-ID bit 31).
      sdo.write(n, idx(0x1400, k), 1, rcob | 0x80000000u, 4);
      sdo.write(n, idx(0x1800, k), 1, tcob | 0x80000000u, 4);
      if (k < ax.rpdo_count) {
        const auto entries = ax.rpdo[k].mapping_entries();
        sdo.write(n, idx(0x1600, k), 0, 0, 1);
        for (std::size_t e = 0; e < entries.size(); ++e) {
          sdo.write(n, idx(0x1600, k), static_cast<std::uint8_t>(e + 1), entries[e], 4);
        }
        sdo.write(n, idx(0x1600, k), 0, static_cast<std::uint32_t>(entries.size()), 1);
        sdo.write(n, idx(0x1400, k), 2, 1, 1);  // synchronous: act on the next SYNC
        sdo.write(n, idx(0x1400, k), 1, rcob, 4);
      }
      if (k < ax.tpdo_count) {
        const auto entries = ax.tpdo[k].mapping_entries();
        sdo.write(n, idx(0x1A00, k), 0, 0, 1);
        for (std::size_t e = 0; e < entries.size(); ++e) {
          sdo.write(n, idx(0x1A00, k), static_cast<std::uint8_t>(e + 1), entries[e], 4);
        }
        sdo.write(n, idx(0x1A00, k), 0, static_cast<std::uint32_t>(entries.size()), 1);
        sdo.write(n, idx(0x1800, k), 2, 1, 1);  // synchronous, every SYNC
        sdo.write(n, idx(0x1800, k), 1, tcob, 4);
      }
    }
    sdo.write(n, 0x1017, 0, to_ms(a.heartbeat_producer_ns), 2);
    // The drive watches the master: if our heartbeat stops, 6007h decides what it does.
    sdo.write(n, 0x1016, 1, encode_consumer_entry(params_.master_node_id, to_ms(params_.drive_consumer_time_ns)), 4);
    sdo.write(n, 0x6007, 0, static_cast<std::uint16_t>(a.abort_connection_option), 2);
    sdo.write(n, cia402::kModesOfOperation, 0, static_cast<std::uint8_t>(a.mode), 1);
  } catch (const SdoError& e) {
    throw std::runtime_error("canopen bus " + params_.name + ": configuring " + where(params_, a) + ": " + e.what());
  }
}

void CanOpenBus::activate() {
  const std::string bus = "canopen bus " + params_.name + " on " + params_.interface;
  CanFrame f;
  while (port_->receive(f)) {
  }
  if (!port_->send(make_nmt(NmtCommand::kResetCommunication, 0))) {
    throw std::runtime_error(bus + ": cannot send NMT reset communication");
  }
  std::uint32_t booted = 0;  // bit per axis
  const std::uint32_t all = (1u << axis_count_) - 1u;
  const rt::Nanos boot_deadline = rt::monotonic_now() + params_.boot_timeout_ns;
  while (booted != all) {
    const rt::Nanos left = boot_deadline - rt::monotonic_now();
    if (left <= 0) break;
    port_->wait_readable(std::min<rt::Nanos>(left, 10 * rt::kNanosPerMilli));
    while (port_->receive(f)) {
      std::uint8_t node = 0;
      NmtState s{};
      if (f.is_echo() || !decode_heartbeat(f, node, s) || s != NmtState::kBootUp) continue;
      for (std::size_t i = 0; i < axis_count_; ++i) {
        if (axes_[i].node == node) booted |= 1u << i;
      }
    }
  }
  if (booted != all) {
    std::string missing;
    for (std::size_t i = 0; i < axis_count_; ++i) {
      if ((booted & (1u << i)) == 0) missing += (missing.empty() ? "" : ", ") + std::to_string(axes_[i].node);
    }
    throw std::runtime_error(bus + ": node(s) " + missing + " did not boot within " +
                             std::to_string(params_.boot_timeout_ns / rt::kNanosPerMilli) +
                             " ms after NMT reset communication (no boot-up message); nothing was enabled");
  }
  for (std::size_t i = 0; i < axis_count_; ++i) configure_node(i);

  for (std::size_t i = 0; i < axis_count_; ++i) {
    Axis& a = axes_[i];
    a.heartbeat.reset();
    a.clock.reset();
    a.diag = CanOpenAxisDiagnostics{};
    a.stale_cycles = 0;
    a.bad_in_row = 0;
    a.fault_reported = false;
    a.has_data = false;
    a.tpdo_seen_mask = 0;
  }
  bus_off_ = false;
  error_passive_ = false;
  port_->send(make_heartbeat(params_.master_node_id, NmtState::kOperational));
  if (!port_->send(make_nmt(NmtCommand::kStart, 0))) throw std::runtime_error(bus + ": cannot send NMT start");

  // Wait until every node's heartbeat says operational, so the consumers are armed before the
  // first cycle (a node that never gets there is a start-up failure, not a fault in the cycle).
  std::uint32_t up = 0;
  const rt::Nanos deadline = rt::monotonic_now() + params_.boot_timeout_ns;
  master_heartbeat_ = HeartbeatProducer(params_.master_heartbeat_ns);
  while (up != all && rt::monotonic_now() < deadline) {
    port_->wait_readable(rt::kNanosPerMilli);
    if (master_heartbeat_.due(rt::monotonic_now())) {
      port_->send(make_heartbeat(params_.master_node_id, NmtState::kOperational));
    }
    while (port_->receive(f)) {
      std::uint8_t node = 0;
      NmtState s{};
      if (f.is_echo() || !decode_heartbeat(f, node, s)) continue;
      for (std::size_t i = 0; i < axis_count_; ++i) {
        if (axes_[i].node == node && s == NmtState::kOperational) {
          axes_[i].heartbeat.on_heartbeat(s, f.rx_ns != 0 ? f.rx_ns : rt::monotonic_now());
          up |= 1u << i;
        }
      }
    }
  }
  if (up != all) {
    std::string missing;
    for (std::size_t i = 0; i < axis_count_; ++i) {
      if ((up & (1u << i)) == 0) missing += (missing.empty() ? "" : ", ") + std::to_string(axes_[i].node);
    }
    throw std::runtime_error(bus + ": node(s) " + missing + " did not report operational after NMT start");
  }
  started_ = true;
}

void CanOpenBus::fill_diagnostics(rt::BusDiagnostics& out) const noexcept {
  out.reported = true;
  out.frames_received = 0;
  out.bad_frames = unknown_frames_;
  for (std::size_t i = 0; i < axis_count_; ++i) {
    out.frames_received += axes_[i].diag.tpdos;
    out.bad_frames += axes_[i].diag.bad_frames;
  }
}

void CanOpenBus::deactivate() noexcept {
  if (!started_) return;
  // Stopped nodes leave operation; their own 6007h handling brings the power stage down.
  port_->send(make_nmt(NmtCommand::kEnterPreOperational, 0));
  started_ = false;
}

void CanOpenBus::bad_frame(std::size_t i, EventSink& events) noexcept {
  Axis& a = axes_[i];
  ++a.diag.bad_frames;
  ++a.bad_in_row;
  degraded_this_cycle_ = true;
  if (a.bad_in_row >= params_.frame_error_limit && !a.diag.frame_fault) {
    a.diag.frame_fault = true;
    events.post(rt::Severity::kFault, rt::EventCode::kFrameError, static_cast<int>(i),
                static_cast<double>(a.bad_in_row), static_cast<double>(params_.frame_error_limit));
  }
}

void CanOpenBus::latch_bus_off(EventSink& events) noexcept {
  if (bus_off_) return;
  bus_off_ = true;
  events.post(rt::Severity::kFault, rt::EventCode::kBusOff, -1);
  for (std::size_t i = 0; i < axis_count_; ++i) axes_[i].diag.lost = true;
}

void CanOpenBus::handle(const CanFrame& f, EventSink& events) noexcept {
  if (f.is_error()) {
    CanErrorInfo info;
    decode_can_error(f, info);
    if (info.bus_off) latch_bus_off(events);
    if (info.error_passive && !error_passive_) {
      error_passive_ = true;
      events.post(rt::Severity::kWarning, rt::EventCode::kBusErrorPassive, -1);
    }
    if (info.back_to_active) error_passive_ = false;
    degraded_this_cycle_ = true;
    return;
  }
  if (f.is_echo()) {
    if (is_sync(f) && f.rx_ns != 0) {
      note_sync(f.rx_ns);  // the kernel's stamp of our SYNC going out: the DC reference
      sync_echo_seen_ = true;
    }
    return;
  }
  const Route r = f.id < routes_.size() ? routes_[f.id] : Route{};
  if (r.kind == Kind::kNone) {
    ++unknown_frames_;
    return;
  }
  Axis& a = axes_[r.axis];
  const int axis = r.axis;
  switch (r.kind) {
    case Kind::kTpdo: {
      if (!a.tpdo[r.pdo].unpack(f, a.in)) {
        bad_frame(r.axis, events);
        return;
      }
      a.bad_in_row = 0;
      ++a.diag.tpdos;
      a.tpdo_seen_mask = static_cast<std::uint8_t>(a.tpdo_seen_mask | (1u << r.pdo));
      a.last_rx = f.rx_ns;
      if (static_cast<int>(r.pdo) == a.timestamp_tpdo && last_sync_ns_ != 0) {
        a.clock.add_matched(sync_history_.data(), sync_history_count_, a.in.timestamp_us);
      }
      return;
    }
    case Kind::kEmcy: {
      Emergency e;
      if (!decode_emcy(f, e)) {
        bad_frame(r.axis, events);
        return;
      }
      ++a.diag.emergencies;
      a.diag.last_emcy_code = e.error_code;
      a.in.error_code = e.error_code;
      events.post(e.error_code == emcy_code::kNoError ? rt::Severity::kInfo : rt::Severity::kFault,
                  rt::EventCode::kEmergency, axis, static_cast<double>(e.error_code), 0.0, e.raw.data(), 8);
      return;
    }
    case Kind::kHeartbeat: {
      std::uint8_t node = 0;
      NmtState s{};
      if (!decode_heartbeat(f, node, s)) {
        bad_frame(r.axis, events);
        return;
      }
      if (started_ && s != NmtState::kOperational && !a.diag.lost) {
        // A boot-up or a stopped node in the cycle: it reset or left operation by itself.
        a.diag.lost = true;
        events.post(rt::Severity::kFault, rt::EventCode::kHeartbeatLost, axis, static_cast<double>(s));
        return;
      }
      a.heartbeat.on_heartbeat(s, f.rx_ns != 0 ? f.rx_ns : rt::monotonic_now());
      return;
    }
    case Kind::kNone: return;
  }
}

void CanOpenBus::note_sync(rt::Nanos t) noexcept {
  last_sync_ns_ = t;
  if (sync_history_count_ == kSyncHistory) {
    for (std::size_t i = 1; i < kSyncHistory; ++i) sync_history_[i - 1] = sync_history_[i];
    --sync_history_count_;
  }
  sync_history_[sync_history_count_++] = t;
}

BusStatus CanOpenBus::receive(rt::Nanos t_k, ProcessImage& image, EventSink& events) noexcept {
  if (ack_requested_.exchange(false, std::memory_order_relaxed)) {
    bus_off_ = false;
    for (std::size_t i = 0; i < axis_count_; ++i) {
      Axis& a = axes_[i];
      a.diag.lost = a.diag.stale = a.diag.frame_fault = false;
      a.stale_cycles = a.bad_in_row = 0;
      a.heartbeat.reset();
    }
  }
  degraded_this_cycle_ = false;
  CanFrame f;
  for (std::size_t n = 0; n < kMaxFramesPerReceive && port_->receive(f); ++n) handle(f, events);

  // t_k stands for "now": the loop woke for it, and a clock read costs a system call.
  const rt::Nanos now = t_k;
  bool fault = bus_off_;
  image.axis_count = axis_count_;
  for (std::size_t i = 0; i < axis_count_; ++i) {
    Axis& a = axes_[i];
    AxisFeedback& fb = image.feedback[i];
    const bool fresh = a.tpdo_seen_mask == a.tpdo_all_mask;
    a.tpdo_seen_mask = 0;
    if (fresh) {
      a.stale_cycles = 0;
      a.has_data = true;
      fb.position_rad = a.scaling.counts_to_rad(a.in.position);
      fb.velocity_rad_s = a.scaling.counts_s_to_rad_s(a.in.velocity);
      fb.torque_nm = a.scaling.permille_to_nm(a.in.torque);
      fb.torque_reported = a.torque_mapped;
      fb.statusword = a.in.statusword;
      fb.mode_display = cia402::decode_mode(a.in.mode_display);
      fb.error_code = a.in.error_code;
      fb.received_ns = a.last_rx;
      fb.sample_time_ns = a.timestamp_tpdo >= 0 && a.clock.samples() >= 8 ? a.clock.to_master(a.in.timestamp_us)
                                                                           : last_sync_ns_;
    } else if (started_ && a.has_data) {
      // Counted from the first data after start: a node that never sent any is a boot or
      // heartbeat failure, not stale feedback.
      ++a.stale_cycles;
      if (a.stale_cycles >= params_.stale_after_cycles && !a.diag.stale) {
        a.diag.stale = true;
        events.post(rt::Severity::kFault, rt::EventCode::kFeedbackStale, static_cast<int>(i),
                    static_cast<double>(a.stale_cycles), static_cast<double>(params_.stale_after_cycles));
      }
    }
    // Control never sees stale data as fresh: once stale, an axis stays not-fresh until reset.
    fb.fresh = fresh && !a.diag.stale && !a.diag.lost && !bus_off_;

    if (started_ && !a.diag.lost && a.heartbeat.check(now)) {
      a.diag.lost = true;
      events.post(rt::Severity::kFault, rt::EventCode::kHeartbeatLost, static_cast<int>(i),
                  static_cast<double>(emcy_code::kHeartbeatError),
                  static_cast<double>(a.heartbeat.consumer_time() / rt::kNanosPerMilli));
    }
    const cia402::DriveState s = cia402::decode_state(a.in.statusword);
    const bool drive_fault = a.has_data && (s == cia402::DriveState::kFault || s == cia402::DriveState::kFaultReactionActive);
    if (drive_fault && !a.fault_reported) {
      events.post(rt::Severity::kFault, rt::EventCode::kDriveFault, static_cast<int>(i),
                  static_cast<double>(a.in.statusword), static_cast<double>(a.in.error_code));
    }
    a.fault_reported = drive_fault;
    a.diag.sync_error_ns = a.clock.sync_error_ns();
    a.diag.drift_ppm = a.clock.drift_ppm();
    a.diag.offset_ns = a.clock.offset_ns();
    a.diag.sync_samples = a.clock.samples();
    fault = fault || a.diag.lost || a.diag.stale || a.diag.frame_fault || drive_fault;
  }
  if (fault) return BusStatus::kFault;
  return degraded_this_cycle_ || error_passive_ ? BusStatus::kDegraded : BusStatus::kOk;
}

BusStatus CanOpenBus::transmit(rt::Nanos t_k, const ProcessImage& image, EventSink& /*events*/) noexcept {
  bool ok = true;
  port_->begin_batch();
  for (std::size_t i = 0; i < axis_count_; ++i) {
    const Axis& a = axes_[i];
    const AxisCommand& c = image.command[i];
    RawOutputs o;
    o.controlword = c.controlword;
    o.mode = static_cast<std::int8_t>(c.mode);
    o.target_position = a.scaling.rad_to_counts(c.target_position_rad);
    o.target_velocity = a.scaling.rad_s_to_counts_s(c.target_velocity_rad_s);
    o.target_torque = a.scaling.nm_to_permille(c.target_torque_nm);
    for (std::size_t n = 0; n < a.rpdo_count; ++n) {
      CanFrame f;
      f.id = cob::rpdo(static_cast<int>(n), a.node);
      a.rpdo[n].pack(o, f);
      ok = port_->send(f) && ok;
    }
  }
  // SYNC after the RPDOs: the drives apply these targets at this SYNC.
  ok = port_->send(make_sync()) && ok;
  // Without our own frames looped back, t_k is the best SYNC time we have.
  if (!sync_echo_seen_) note_sync(t_k);
  if (master_heartbeat_.due(t_k)) {
    ok = port_->send(make_heartbeat(params_.master_node_id, NmtState::kOperational)) && ok;
  }
  ok = port_->flush() && ok;
  if (bus_off_) return BusStatus::kFault;
  return ok ? BusStatus::kOk : BusStatus::kDegraded;
}

}  // namespace motion::drivers::canopen
