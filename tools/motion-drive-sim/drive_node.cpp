#include "tools/motion-drive-sim/drive_node.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/canopen/can_error.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/cia402/drive_state.hpp"

namespace motion::drivesim {

using namespace drivers::canopen;

namespace {
constexpr std::uint32_t kDeviceType = 0x00020192;  // CiA 402 profile 0x0192, servo drive
constexpr double kRatedTorqueMnm = 1000.0;          // 6076h default: 1 N m
}  // namespace

DriveNode::DriveNode(std::uint8_t node_id, const PlantParams& plant, const FaultFlags& flags, std::uint32_t seed)
    : node_(node_id), flags_(flags), rng_(seed), sdo_(node_id, *this), drive_(plant) {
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

drivers::cia402::DriveObjects DriveNode::objects() const {
  drivers::cia402::DriveObjects o;
  o.rated_torque_mnm = static_cast<std::uint32_t>(get(0x6076, 0));
  o.quick_stop_decel_counts_s2 = get(0x6085, 0);
  o.following_window_counts = get(0x6065, 0);
  o.late_target_reached = flags_.late_target_reached;
  return o;
}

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
    case 0x6041: v = drive_.statusword(); break;
    case 0x6061: v = drive_.mode_display(); break;
    case 0x6064: v = std::llround(drive_.position_rad() / drive_.rad_per_count()); break;
    case 0x606C: v = std::llround(drive_.velocity_rad_s() / drive_.rad_per_count()); break;
    case 0x6077: v = std::llround(drive_.torque_nm() / (kRatedTorqueMnm * 1e-6)); break;
    case 0x603F: v = drive_.error_code(); break;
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
    case 0x6040: drive_.controlword(static_cast<std::uint16_t>(v)); break;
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
  booted_at_ = now;
  drive_.power_up(now, static_cast<std::int8_t>(get(0x6060, 0)));
  nmt_ = NmtState::kPreOperational;
  send(port, make_heartbeat(node_, NmtState::kBootUp));
}

void DriveNode::raise_fault(std::uint16_t code, bool emcy, CanPort& port) {
  error_register_ = 0x01;
  drive_.raise_fault(code);
  if (emcy) send(port, make_emcy(node_, code, error_register_));
}

void DriveNode::connection_lost(CanPort& port) {
  switch (get(0x6007, 0)) {
    case 1: raise_fault(emcy_code::kHeartbeatError, false, port); break;
    case 2: drive_.controlword(drivers::cia402::controlword::kDisableVoltage); break;
    case 3: drive_.quick_stop_or_disable(); break;
    default: break;
  }
}

void DriveNode::on_sync(rt::Nanos now, CanPort& port) {
  if (nmt_ != NmtState::kOperational) return;
  ++sync_count_;
  drivers::cia402::DriveTargets t;
  const bool apply = rx_pending_;
  if (rx_pending_) {
    rx_pending_ = false;
    set(0x6040, 0, rx_.controlword);
    t.controlword = rx_.controlword;
    for (const auto& m : rpdo_) {
      if (m.contains(PdoField::kModeOfOperation)) set(0x6060, 0, rx_.mode);
      t.has_position = t.has_position || m.contains(PdoField::kTargetPosition);
      t.has_velocity = t.has_velocity || m.contains(PdoField::kTargetVelocity);
      t.has_torque = t.has_torque || m.contains(PdoField::kTargetTorque);
    }
    t.position_counts = rx_.target_position;
    t.velocity_counts_s = rx_.target_velocity;
    t.torque_permille = rx_.target_torque;
  }
  const drivers::cia402::DriveSample s =
      drive_.on_sync(now, apply ? &t : nullptr, static_cast<std::int8_t>(get(0x6060, 0)), objects());
  if (suppress_left_ > 0) {
    --suppress_left_;
    return;
  }
  RawInputs in;
  in.statusword = s.statusword;
  in.mode_display = s.mode_display;
  in.position = s.position_counts;
  in.velocity = s.velocity_counts_s;
  in.torque = s.torque_permille;
  in.error_code = s.error_code;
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
          drive_.clear_error();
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
  drive_.advance_to(now, objects());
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
