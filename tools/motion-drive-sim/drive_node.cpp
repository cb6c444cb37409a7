#include "tools/motion-drive-sim/drive_node.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "drivers/canopen/can_error.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/cia402/drive_state.hpp"

namespace motion::drivesim {

using namespace drivers::canopen;
using drivers::cia402::DriveState;

namespace {
constexpr rt::Nanos kSubstep = 100 * rt::kNanosPerMicro;
constexpr std::uint32_t kDeviceType = 0x00020192;  // CiA 402 profile 0x0192, servo drive
constexpr double kRatedTorqueMnm = 1000.0;          // 6076h default: 1 N m
}  // namespace

DriveNode::DriveNode(std::uint8_t node_id, const PlantParams& plant, const FaultFlags& flags, std::uint32_t seed)
    : node_(node_id), plant_(plant), flags_(flags), rng_(seed), sdo_(node_id, *this) {
  define(0x1000, 0, 4, kDeviceType, false);
  define(0x1001, 0, 1, 0, false);
  od_[key(0x1008, 0)] = Entry{0, 0, false, "motion-drive-sim"};
  define(0x1013, 0, 4, 0, false);
  define(0x1016, 0, 1, 1, false);
  define(0x1016, 1, 4, 0);
  define(0x1017, 0, 2, 0);
  define(0x1018, 0, 1, 4, false);
  define(0x1018, 1, 4, 0x00000C0D, false);  // vendor
  define(0x1018, 2, 4, 0x00000402, false);  // product
  define(0x1018, 3, 4, 0x00010000, false);  // revision
  define(0x1018, 4, 4, node_id, false);     // serial
  for (std::uint16_t n = 0; n < 4; ++n) {
    define(static_cast<std::uint16_t>(0x1400 + n), 0, 1, 2, false);
    define(static_cast<std::uint16_t>(0x1400 + n), 1, 4, 0);
    define(static_cast<std::uint16_t>(0x1400 + n), 2, 1, 1);
    define(static_cast<std::uint16_t>(0x1800 + n), 0, 1, 2, false);
    define(static_cast<std::uint16_t>(0x1800 + n), 1, 4, 0);
    define(static_cast<std::uint16_t>(0x1800 + n), 2, 1, 1);
    for (std::uint8_t s = 0; s <= 8; ++s) {
      define(static_cast<std::uint16_t>(0x1600 + n), s, s == 0 ? 1 : 4, 0);
      define(static_cast<std::uint16_t>(0x1A00 + n), s, s == 0 ? 1 : 4, 0);
    }
  }
  for (std::uint16_t i = 0x2000; i <= 0x2007; ++i) define(i, 0, i == 0x2002 || i == 0x2004 ? 2 : 1, 0);
  define(0x6007, 0, 2, 3);
  define(0x603F, 0, 2, 0, false);
  define(0x6040, 0, 2, 0);
  define(0x6041, 0, 2, 0, false);
  define(0x605A, 0, 2, 2);   // quick stop option: ramp, then Switch On Disabled
  define(0x605E, 0, 2, 1);   // fault reaction: ramp
  define(0x6060, 0, 1, 10);
  define(0x6061, 0, 1, 10, false);
  define(0x6064, 0, 4, 0, false);
  define(0x6065, 0, 4, 5000);  // following error window, counts
  define(0x6066, 0, 2, 10);    // following error time-out, ms
  define(0x606C, 0, 4, 0, false);
  define(0x6071, 0, 2, 0);
  define(0x6076, 0, 4, static_cast<std::int64_t>(kRatedTorqueMnm));
  define(0x6077, 0, 2, 0, false);
  define(0x607A, 0, 4, 0);
  define(0x6085, 0, 4, static_cast<std::int64_t>(plant.counts_per_rev * 20.0));  // 20 rev/s²
  define(0x60FF, 0, 4, 0);
  reset_communication();
}

void DriveNode::define(std::uint16_t i, std::uint8_t s, std::uint8_t bytes, std::int64_t v, bool writable) {
  od_[key(i, s)] = Entry{bytes, v, writable, {}};
}
std::int64_t DriveNode::get(std::uint16_t i, std::uint8_t s) const {
  const auto it = od_.find(key(i, s));
  return it == od_.end() ? 0 : it->second.value;
}
void DriveNode::set(std::uint16_t i, std::uint8_t s, std::int64_t v) { od_[key(i, s)].value = v; }

double DriveNode::rad_per_count() const { return 2.0 * std::numbers::pi / plant_.counts_per_rev; }

std::uint32_t DriveNode::local_time_us(rt::Nanos now) const {
  const double local_ns = static_cast<double>(now) * (1.0 + flags_.drift_ppm * 1e-6) + flags_.offset_us * 1e3;
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(local_ns / 1000.0));
}

void DriveNode::reset_communication() {
  // Predefined connection set: RPDO1 = controlword + target position, TPDO1 = statusword + position.
  for (std::uint16_t n = 0; n < 4; ++n) {
    set(static_cast<std::uint16_t>(0x1400 + n), 1, cob::rpdo(n, node_) | (n == 0 ? 0u : 0x80000000u));
    set(static_cast<std::uint16_t>(0x1800 + n), 1, cob::tpdo(n, node_) | (n == 0 ? 0u : 0x80000000u));
    set(static_cast<std::uint16_t>(0x1600 + n), 0, 0);
    set(static_cast<std::uint16_t>(0x1A00 + n), 0, 0);
  }
  set(0x1600, 1, encode_mapping(0x6040, 0, 16));
  set(0x1600, 2, encode_mapping(0x607A, 0, 32));
  set(0x1600, 0, 2);
  set(0x1A00, 1, encode_mapping(0x6041, 0, 16));
  set(0x1A00, 2, encode_mapping(0x6064, 0, 32));
  set(0x1A00, 0, 2);
  set(0x1016, 1, 0);
  set(0x1017, 0, 0);
  heartbeat_ = HeartbeatProducer(0);
  master_ = HeartbeatConsumer();
  consumer_tripped_ = false;
  rebuild_pdos();
}

std::uint32_t DriveNode::check_mapping(std::uint16_t map_index, std::int64_t count) const {
  if (count < 0 || count > 8) return sdo_abort::kInvalidValue;
  const bool rx = map_index < 0x1A00;
  std::vector<std::pair<std::uint16_t, std::uint8_t>> objs;
  for (std::uint8_t s = 1; s <= count; ++s) {
    const auto e = static_cast<std::uint32_t>(get(map_index, s));
    const auto idx = static_cast<std::uint16_t>(e >> 16);
    const auto sub = static_cast<std::uint8_t>((e >> 8) & 0xFF);
    const PdoObject* o = find_pdo_object(idx, sub);
    if (o == nullptr || o->rx != rx || o->bits != (e & 0xFF)) return sdo_abort::kNotMappable;
    objs.emplace_back(idx, sub);
  }
  if (objs.empty()) return 0;
  try {
    (void)PdoMap::compile(objs, rx, "");
  } catch (const std::exception&) {
    return sdo_abort::kPdoTooLong;
  }
  return 0;
}

void DriveNode::rebuild_pdos() {
  rpdo_.clear();
  tpdo_.clear();
  rpdo_cob_.clear();
  tpdo_cob_.clear();
  for (std::uint16_t n = 0; n < 4; ++n) {
    for (const bool rx : {true, false}) {
      const auto comm = static_cast<std::uint16_t>((rx ? 0x1400 : 0x1800) + n);
      const auto map = static_cast<std::uint16_t>((rx ? 0x1600 : 0x1A00) + n);
      const auto cobid = static_cast<std::uint32_t>(get(comm, 1));
      const std::int64_t count = get(map, 0);
      if ((cobid & 0x80000000u) != 0 || count == 0) continue;
      std::vector<std::pair<std::uint16_t, std::uint8_t>> objs;
      for (std::uint8_t s = 1; s <= count; ++s) {
        const auto e = static_cast<std::uint32_t>(get(map, s));
        objs.emplace_back(static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>((e >> 8) & 0xFF));
      }
      try {
        (rx ? rpdo_ : tpdo_).push_back(PdoMap::compile(objs, rx, ""));
        (rx ? rpdo_cob_ : tpdo_cob_).push_back(cobid & 0x7FF);
      } catch (const std::exception&) {
      }
    }
  }
}

std::uint32_t DriveNode::read(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t>& out) {
  const auto it = od_.find(key(index, sub));
  if (it == od_.end()) {
    const auto any = od_.lower_bound(key(index, 0));
    return any != od_.end() && (any->first >> 8) == index ? sdo_abort::kNoSubIndex : sdo_abort::kNoObject;
  }
  std::int64_t v = it->second.value;
  switch (index) {
    case 0x6041: v = dsm_.statusword(); break;
    case 0x6061: v = mode_display_; break;
    case 0x6064: v = std::llround(q_ / rad_per_count()); break;
    case 0x606C: v = std::llround(v_ / rad_per_count()); break;
    case 0x6077: v = std::llround(tau_ / (kRatedTorqueMnm * 1e-6)); break;
    case 0x603F: v = error_code_; break;
    case 0x1001: v = error_register_; break;
    case 0x1013: v = local_time_us(last_now_); break;
    default: break;
  }
  if (!it->second.text.empty()) {
    out.assign(it->second.text.begin(), it->second.text.end());
    return 0;
  }
  out.resize(it->second.bytes);
  put_integer(out.data(), v, it->second.bytes);
  return 0;
}

std::uint32_t DriveNode::write(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& in) {
  const auto it = od_.find(key(index, sub));
  if (it == od_.end()) {
    const auto any = od_.lower_bound(key(index, 0));
    return any != od_.end() && (any->first >> 8) == index ? sdo_abort::kNoSubIndex : sdo_abort::kNoObject;
  }
  Entry& e = it->second;
  if (!e.writable) return sdo_abort::kReadOnly;
  if (in.size() > e.bytes) return sdo_abort::kLengthTooHigh;
  if (in.size() < e.bytes) return sdo_abort::kLengthTooLow;
  const bool is_signed = index == 0x6007 || index == 0x6060 || index == 0x607A || index == 0x60FF ||
                         index == 0x6071 || index == 0x605A || index == 0x605E || index == 0x2003;
  const std::int64_t v = get_integer(in.data(), e.bytes, is_signed);
  const bool mapping = (index >= 0x1600 && index <= 0x1603) || (index >= 0x1A00 && index <= 0x1A03);
  if (mapping) {
    if (sub == 0) {
      if (const std::uint32_t code = check_mapping(index, v); code != 0) return code;
    } else if (get(index, 0) != 0) {
      return sdo_abort::kDeviceState;  // entries change only while sub 0 is 0
    }
  }
  e.value = v;
  switch (index) {
    case 0x1016: master_ = HeartbeatConsumer(consumer_entry_node(static_cast<std::uint32_t>(v)),
                                             consumer_entry_time_ms(static_cast<std::uint32_t>(v)) * rt::kNanosPerMilli);
      consumer_tripped_ = false;
      break;
    case 0x1017: heartbeat_ = HeartbeatProducer(v * rt::kNanosPerMilli); break;
    case 0x6040: dsm_.on_controlword(static_cast<std::uint16_t>(v)); break;
    case 0x2000: pending_fault_ = static_cast<int>(v); break;
    case 0x2001: heartbeat_stopped_ = v != 0; break;
    case 0x2002: suppress_left_ = static_cast<std::uint32_t>(v); break;
    case 0x2003: flags_.pdo_length_delta = static_cast<int>(v); break;
    case 0x2004: flags_.sdo_delay_ms = static_cast<std::uint32_t>(v); break;
    case 0x2005: flags_.late_target_reached = v != 0; break;
    case 0x2006: pending_bus_error_ = static_cast<int>(v); break;
    case 0x2007: pending_garbage_ = static_cast<int>(v); break;
    default: break;
  }
  if (mapping || (index >= 0x1400 && index <= 0x1403) || (index >= 0x1800 && index <= 0x1803)) rebuild_pdos();
  return 0;
}

void DriveNode::send(CanPort& port, const CanFrame& f) {
  if (!flags_.silent && !port.send(f)) ++send_failures_;
}

void DriveNode::power_up(rt::Nanos now, CanPort& port) {
  last_now_ = now;
  plant_t_ = now;
  booted_at_ = now;
  dsm_ = drivers::cia402::DeviceStateMachine{};
  dsm_.power_up_done();
  mode_display_ = static_cast<std::int8_t>(get(0x6060, 0));
  nmt_ = NmtState::kPreOperational;
  send(port, make_heartbeat(node_, NmtState::kBootUp));
}

void DriveNode::raise_fault(std::uint16_t code, bool emcy, CanPort& port) {
  error_code_ = code;
  error_register_ = 0x01;
  dsm_.raise_fault();
  qs_v_ref_ = v_;
  if (emcy) send(port, make_emcy(node_, code, error_register_));
}

void DriveNode::connection_lost(CanPort& port) {
  switch (get(0x6007, 0)) {
    case 1: raise_fault(emcy_code::kHeartbeatError, false, port); break;
    case 2: dsm_.on_controlword(drivers::cia402::controlword::kDisableVoltage); break;
    case 3:
      dsm_.on_controlword(dsm_.state() == DriveState::kOperationEnabled ? drivers::cia402::controlword::kQuickStop
                                                                         : drivers::cia402::controlword::kDisableVoltage);
      qs_v_ref_ = v_;
      break;
    default: break;
  }
}

void DriveNode::advance_to(rt::Nanos now) {
  const double dt = rt::to_seconds(kSubstep);
  const double decel = static_cast<double>(get(0x6085, 0)) * rad_per_count();
  const double rated_nm = static_cast<double>(get(0x6076, 0)) * 1e-3;
  const double tau_max = plant_.torque_limit_permille * 1e-3 * rated_nm;
  while (plant_t_ + kSubstep <= now) {
    plant_t_ += kSubstep;
    const DriveState s = dsm_.state();
    if (static_cast<std::uint8_t>(s) != prev_state_) {
      if (s == DriveState::kQuickStopActive || s == DriveState::kFaultReactionActive) qs_v_ref_ = v_;
      if (s == DriveState::kOperationEnabled) {
        integ_ = 0.0;
      }
      prev_state_ = static_cast<std::uint8_t>(s);
    }
    double tau = 0.0;
    if (s == DriveState::kOperationEnabled) {
      switch (mode_display_) {
        case 8: {
          const double v_ff = (target_q_ - prev_target_q_) / sync_interval_s_;
          tau = plant_.position_kp * (target_q_ - q_) + plant_.position_kd * (v_ff - v_);
          break;
        }
        case 9: {
          const double err = target_v_ - v_;
          integ_ += err * dt;
          tau = plant_.velocity_kp * err + plant_.velocity_ki * integ_;
          break;
        }
        default: tau = target_tau_; break;
      }
    } else if (s == DriveState::kQuickStopActive || s == DriveState::kFaultReactionActive) {
      const double step = decel * dt;
      qs_v_ref_ = std::abs(qs_v_ref_) <= step ? 0.0 : qs_v_ref_ - std::copysign(step, qs_v_ref_);
      tau = plant_.inertia_kgm2 * 300.0 * (qs_v_ref_ - v_);
      if (qs_v_ref_ == 0.0 && std::abs(v_) < 0.01) {
        if (s == DriveState::kQuickStopActive) dsm_.quick_stop_done();
        else dsm_.fault_reaction_done();
      }
    } else {
      v_ = 0.0;  // brake engaged
      tau_ = 0.0;
      continue;
    }
    tau = std::clamp(tau, -tau_max, tau_max);
    tau_ = tau;
    const double friction = plant_.viscous_nms * v_ + plant_.coulomb_nm * std::tanh(v_ / 0.01);
    v_ += (tau - friction) / plant_.inertia_kgm2 * dt;
    q_ += v_ * dt;
  }
}

void DriveNode::on_sync(rt::Nanos now, CanPort& port) {
  if (nmt_ != NmtState::kOperational) return;
  ++sync_count_;
  // The feed-forward velocity divides by the real SYNC interval: a late SYNC is not a fast target.
  if (last_sync_ns_ != 0 && now > last_sync_ns_) {
    sync_interval_s_ = std::clamp(rt::to_seconds(now - last_sync_ns_), 2e-4, 0.02);
  }
  last_sync_ns_ = now;
  advance_to(now);
  if (rx_pending_) {
    rx_pending_ = false;
    set(0x6040, 0, rx_.controlword);
    dsm_.on_controlword(rx_.controlword);
    for (const auto& m : rpdo_) {
      if (m.contains(PdoField::kModeOfOperation)) set(0x6060, 0, rx_.mode);
      if (m.contains(PdoField::kTargetPosition)) {
        prev_target_q_ = target_q_;
        target_q_ = rx_.target_position * rad_per_count();
      }
      if (m.contains(PdoField::kTargetVelocity)) target_v_ = rx_.target_velocity * rad_per_count();
      if (m.contains(PdoField::kTargetTorque)) {
        target_tau_ = rx_.target_torque * 1e-6 * static_cast<double>(get(0x6076, 0));
      }
    }
  }
  if (dsm_.state() != DriveState::kOperationEnabled) {
    target_q_ = prev_target_q_ = q_;  // a drive that is not enabled follows its own position
  }
  // The drive takes a new mode at the SYNC (a real one only while not producing torque in it).
  const auto requested = static_cast<std::int8_t>(get(0x6060, 0));
  if (requested >= 8 && requested <= 10) mode_display_ = requested;

  if (suppress_left_ > 0) {
    --suppress_left_;
    return;
  }
  RawInputs in;
  std::uint16_t extra = 0;
  const bool enabled = dsm_.state() == DriveState::kOperationEnabled;
  if (enabled) extra |= 0x1000;  // drive follows the command value
  const bool at_target = std::abs(target_q_ - q_) < 100 * rad_per_count() && std::abs(v_) < 0.05;
  target_reached_delay_ = at_target ? target_reached_delay_ + 1 : 0;
  if (at_target && (!flags_.late_target_reached || target_reached_delay_ > 50)) extra |= 0x0400;
  if (enabled && mode_display_ == 8 && std::abs(target_q_ - q_) > static_cast<double>(get(0x6065, 0)) * rad_per_count()) {
    extra |= 0x2000;  // following error
  }
  in.statusword = dsm_.statusword(extra);
  in.mode_display = mode_display_;
  in.position = static_cast<std::int32_t>(std::llround(q_ / rad_per_count()));
  in.velocity = static_cast<std::int32_t>(std::llround(v_ / rad_per_count()));
  in.torque = static_cast<std::int16_t>(std::clamp<long long>(std::llround(tau_ / (static_cast<double>(get(0x6076, 0)) * 1e-6)), -32768, 32767));
  in.error_code = error_code_;
  in.timestamp_us = local_time_us(now);
  for (std::size_t n = 0; n < tpdo_.size(); ++n) {
    CanFrame f;
    f.id = tpdo_cob_[n];
    tpdo_[n].pack(in, f);
    f.len = static_cast<std::uint8_t>(std::clamp(static_cast<int>(f.len) + flags_.pdo_length_delta, 0, 8));
    send(port, f);
  }
}

void DriveNode::on_frame(const CanFrame& f, rt::Nanos now, CanPort& port) {
  if (flags_.silent || f.is_error()) return;
  last_now_ = now;
  NmtCommand cmd{};
  std::uint8_t target = 0;
  if (decode_nmt(f, cmd, target)) {
    if (target != 0 && target != node_) return;
    switch (cmd) {
      case NmtCommand::kStart:
        nmt_ = NmtState::kOperational;
        operational_since_ = now;
        break;
      case NmtCommand::kStop:
      case NmtCommand::kEnterPreOperational:
        if (nmt_ == NmtState::kOperational) connection_lost(port);
        nmt_ = cmd == NmtCommand::kStop ? NmtState::kStopped : NmtState::kPreOperational;
        break;
      case NmtCommand::kResetNode:
      case NmtCommand::kResetCommunication:
        if (nmt_ == NmtState::kOperational) connection_lost(port);
        reset_communication();
        if (cmd == NmtCommand::kResetNode) {
          error_code_ = 0;
          error_register_ = 0;
        }
        nmt_ = NmtState::kPreOperational;
        send(port, make_heartbeat(node_, NmtState::kBootUp));
        break;
    }
    return;
  }
  if (is_sync(f)) {
    on_sync(f.rx_ns != 0 ? f.rx_ns : now, port);
    return;
  }
  std::uint8_t hb_node = 0;
  NmtState hb_state{};
  if (decode_heartbeat(f, hb_node, hb_state)) {
    if (hb_node == master_.node() && master_.consumer_time() > 0) master_.on_heartbeat(hb_state, now);
    return;
  }
  if (f.id == cob::kSdoRx + node_) {
    if (nmt_ == NmtState::kStopped) return;
    CanFrame out;
    if (sdo_.on_frame(f, out)) {
      if (flags_.sdo_delay_ms > 0) {
        delayed_.push_back({now + static_cast<rt::Nanos>(flags_.sdo_delay_ms) * rt::kNanosPerMilli, out});
      } else {
        send(port, out);
      }
    }
    return;
  }
  if (nmt_ != NmtState::kOperational) return;
  for (std::size_t n = 0; n < rpdo_.size(); ++n) {
    if (f.id == rpdo_cob_[n]) {
      if (rpdo_[n].unpack(f, rx_)) rx_pending_ = true;  // a wrong-length RPDO is ignored
      return;
    }
  }
}

void DriveNode::tick(rt::Nanos now, CanPort& port) {
  if (flags_.silent) return;
  last_now_ = now;
  advance_to(now);
  if (!heartbeat_stopped_ && nmt_ != NmtState::kBootUp && heartbeat_.due(now)) {
    send(port, make_heartbeat(node_, nmt_));
  }
  if (!consumer_tripped_ && master_.check(now)) {
    consumer_tripped_ = true;
    send(port, make_emcy(node_, emcy_code::kHeartbeatError, 0x11));
    connection_lost(port);
  }
  while (!delayed_.empty() && delayed_.front().due <= now) {
    send(port, delayed_.front().frame);
    delayed_.pop_front();
  }
  if (pending_fault_ != 0) {
    raise_fault(emcy_code::kMotorOverTemperature, pending_fault_ == 1, port);
    pending_fault_ = 0;
  }
  if (pending_bus_error_ != 0) {
    send(port, make_can_error(pending_bus_error_ == 2, pending_bus_error_ == 1));
    pending_bus_error_ = 0;
  }
  for (; pending_garbage_ > 0; --pending_garbage_) {
    CanFrame g;
    g.id = static_cast<std::uint32_t>(rng_() % 0x800);
    g.len = static_cast<std::uint8_t>(rng_() % 9);
    for (auto& b : g.data) b = static_cast<std::uint8_t>(rng_());
    send(port, g);
  }
  if (operational_since_ >= 0) {
    const rt::Nanos up_ms = (now - operational_since_) / rt::kNanosPerMilli;
    if (flags_.fault_after_ms >= 0 && !timed_fault_done_ && up_ms >= flags_.fault_after_ms) {
      timed_fault_done_ = true;
      raise_fault(emcy_code::kMotorOverTemperature, !flags_.fault_without_emcy, port);
    }
    if (flags_.heartbeat_stop_after_ms >= 0 && !timed_hb_done_ && up_ms >= flags_.heartbeat_stop_after_ms) {
      timed_hb_done_ = true;
      heartbeat_stopped_ = true;
    }
    if (flags_.suppress_tpdo_after_ms >= 0 && !timed_suppress_done_ && up_ms >= flags_.suppress_tpdo_after_ms) {
      timed_suppress_done_ = true;
      suppress_left_ = flags_.suppress_cycles;
    }
    if (flags_.bus_error_after_ms >= 0 && !timed_bus_done_ && up_ms >= flags_.bus_error_after_ms) {
      timed_bus_done_ = true;
      pending_bus_error_ = flags_.bus_off ? 2 : 1;
    }
  }
}

}  // namespace motion::drivesim
