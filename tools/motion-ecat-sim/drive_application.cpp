#include "tools/motion-ecat-sim/drive_application.hpp"

#include <cmath>
#include <string>

#include "drivers/canopen/pdo_mapping.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/ethercat/al_state.hpp"
#include "drivers/ethercat/coe_abort.hpp"

namespace motion::ecatsim {

using namespace drivers::ethercat;
namespace sdo_abort = drivers::canopen::sdo_abort;

DriveApplication::DriveApplication(const SlaveIdentity& id, const drivers::cia402::DrivePlantParams& plant) : drive_(plant) {
  define(0x1000, 0, 4, 0x00020192, false);  // CiA 402 profile, servo drive
  const std::string name = "motion-ecat-sim CiA 402 drive";
  od_[key(0x1008, 0)] = Entry{0, 0, false, false, {name.begin(), name.end()}};
  // A software version longer than one mailbox message: its upload needs segments.
  std::string version = "motion-ecat-sim 1.0; CoE SDO expedited, normal and segmented; DC SYNC0; CSP CSV CST;";
  while (version.size() < 300) version += " build note";
  od_[key(0x100A, 0)] = Entry{0, 0, false, false, {version.begin(), version.end()}};
  define(0x1018, 0, 1, 4, false);
  define(0x1018, 1, 4, id.vendor_id, false);
  define(0x1018, 2, 4, id.product_code, false);
  define(0x1018, 3, 4, id.revision, false);
  define(0x1018, 4, 4, id.serial, false);
  for (const std::uint16_t map : {std::uint16_t{0x1600}, std::uint16_t{0x1A00}}) {
    define(map, 0, 1, 0);
    for (std::uint8_t s = 1; s <= PdoLayout::kMaxEntries; ++s) define(map, s, 4, 0);
  }
  define(0x1600, 1, 4, 0x60400010);
  define(0x1600, 2, 4, 0x607A0020);
  define(0x1600, 0, 1, 2);
  define(0x1A00, 1, 4, 0x60410010);
  define(0x1A00, 2, 4, 0x60640020);
  define(0x1A00, 0, 1, 2);
  for (const std::uint16_t a : {std::uint16_t{0x1C12}, std::uint16_t{0x1C13}}) {
    define(a, 0, 1, 1);
    define(a, 1, 2, a == 0x1C12 ? 0x1600 : 0x1A00);
  }
  for (const std::uint16_t s : {std::uint16_t{0x1C32}, std::uint16_t{0x1C33}}) {
    define(s, 0, 1, 2, false);
    define(s, 1, 2, 0);  // sync type: 0 free run, 1 SM event, 2 DC SYNC0
    define(s, 2, 4, 0);  // cycle time, ns
  }
  // A writable scratch domain, larger than one mailbox message: its download needs segments.
  od_[key(0x2010, 0)] = Entry{0, 0, true, false, std::vector<std::uint8_t>(16, 0)};
  define(0x603F, 0, 2, 0, false);
  define(0x6040, 0, 2, 0);
  define(0x6041, 0, 2, 0, false);
  define(0x6060, 0, 1, 8, true, true);
  define(0x6061, 0, 1, 8, false, true);
  define(0x6064, 0, 4, 0, false, true);
  define(0x6065, 0, 4, 5000);
  define(0x606C, 0, 4, 0, false, true);
  define(0x6071, 0, 2, 0, true, true);
  define(0x6076, 0, 4, 1000);
  define(0x6077, 0, 2, 0, false, true);
  define(0x607A, 0, 4, 0, true, true);
  define(0x6085, 0, 4, static_cast<std::int64_t>(plant.counts_per_rev * 20.0));  // 20 rev/s²
  define(0x60FF, 0, 4, 0, true, true);
  objects_ = objects();
}

void DriveApplication::define(std::uint16_t i, std::uint8_t s, std::uint8_t bytes, std::int64_t v, bool writable, bool is_signed) {
  od_[key(i, s)] = Entry{bytes, v, writable, is_signed, {}};
}
std::int64_t DriveApplication::get(std::uint16_t i, std::uint8_t s) const {
  const auto it = od_.find(key(i, s));
  return it == od_.end() ? 0 : it->second.value;
}

drivers::cia402::DriveObjects DriveApplication::objects() const {
  drivers::cia402::DriveObjects o;
  o.rated_torque_mnm = static_cast<std::uint32_t>(get(0x6076, 0));
  o.quick_stop_decel_counts_s2 = get(0x6085, 0);
  o.following_window_counts = get(0x6065, 0);
  return o;
}

std::uint32_t DriveApplication::read(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t>& out) {
  const auto it = od_.find(key(index, sub));
  if (it == od_.end()) {
    const auto any = od_.lower_bound(key(index, 0));
    return any != od_.end() && (any->first >> 8) == index ? sdo_abort::kNoSubIndex : sdo_abort::kNoObject;
  }
  const Entry& e = it->second;
  if (!e.blob.empty() || e.bytes == 0) {
    out = e.blob;
    return 0;
  }
  std::int64_t v = e.value;
  const double rpc = drive_.rad_per_count();
  switch (index) {
    case 0x6041: v = drive_.statusword(); break;
    case 0x6061: v = drive_.mode_display(); break;
    case 0x6064: v = std::llround(drive_.position_rad() / rpc); break;
    case 0x606C: v = std::llround(drive_.velocity_rad_s() / rpc); break;
    case 0x6077: v = std::llround(drive_.torque_nm() / (static_cast<double>(get(0x6076, 0)) * 1e-6)); break;
    case 0x603F: v = drive_.error_code(); break;
    default: break;
  }
  out.resize(e.bytes);
  drivers::canopen::put_integer(out.data(), v, e.bytes);
  return 0;
}

std::uint32_t DriveApplication::write(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& in) {
  const auto it = od_.find(key(index, sub));
  if (it == od_.end()) {
    const auto any = od_.lower_bound(key(index, 0));
    return any != od_.end() && (any->first >> 8) == index ? sdo_abort::kNoSubIndex : sdo_abort::kNoObject;
  }
  Entry& e = it->second;
  if (!e.writable) return sdo_abort::kReadOnly;
  if (e.bytes == 0) {  // domain
    if (in.size() > 1024) return sdo_abort::kLengthTooHigh;
    e.blob = in;
    return 0;
  }
  if (in.size() > e.bytes) return sdo_abort::kLengthTooHigh;
  if (in.size() < e.bytes) return sdo_abort::kLengthTooLow;
  const std::int64_t v = drivers::canopen::get_integer(in.data(), e.bytes, e.is_signed);
  const bool mapping = index == 0x1600 || index == 0x1A00;
  const bool assign = index == 0x1C12 || index == 0x1C13;
  if ((mapping || assign) && sub != 0 && get(index, 0) != 0) return coe_abort::kSubIndexZeroMustBeZero;
  if (mapping && sub == 0) {
    if (v > static_cast<std::int64_t>(PdoLayout::kMaxEntries)) return sdo_abort::kInvalidValue;
    for (std::uint8_t s = 1; s <= v; ++s) {
      const auto m = static_cast<std::uint32_t>(get(index, s));
      const auto* o = drivers::canopen::find_pdo_object(static_cast<std::uint16_t>(m >> 16), static_cast<std::uint8_t>(m >> 8));
      if (o == nullptr || o->rx != (index == 0x1600) || o->bits != (m & 0xFF)) return sdo_abort::kNotMappable;
    }
  }
  if (assign && sub == 0 && v > 1) return sdo_abort::kInvalidValue;
  if (assign && sub == 1 && v != (index == 0x1C12 ? 0x1600 : 0x1A00)) return sdo_abort::kInvalidValue;
  if ((index == 0x1C32 || index == 0x1C33) && sub == 1 && (v < 0 || v > 2)) return sdo_abort::kInvalidValue;
  e.value = v;
  if (index == 0x6040) drive_.controlword(static_cast<std::uint16_t>(v));
  objects_ = objects();
  return 0;
}

PdoLayout DriveApplication::layout_of(std::uint16_t map_index, bool rx, std::uint32_t& al_code) const {
  std::vector<std::pair<std::uint16_t, std::uint8_t>> objs;
  const std::int64_t n = get(map_index, 0);
  for (std::uint8_t s = 1; s <= n; ++s) {
    const auto m = static_cast<std::uint32_t>(get(map_index, s));
    objs.emplace_back(static_cast<std::uint16_t>(m >> 16), static_cast<std::uint8_t>(m >> 8));
  }
  try {
    return PdoLayout::compile(objs, rx, "");
  } catch (const std::exception&) {
    al_code = rx ? al_code::kInvalidOutputMapping : al_code::kInvalidInputMapping;
    return {};
  }
}

std::uint16_t DriveApplication::prepare_process_data(std::uint16_t sm2_length, std::uint16_t sm3_length, bool sync0_active,
                                                     std::uint32_t sync0_cycle_ns) {
  std::uint32_t code = 0;
  rx_ = get(0x1C12, 0) == 1 ? layout_of(0x1600, true, code) : PdoLayout{};
  tx_ = get(0x1C13, 0) == 1 ? layout_of(0x1A00, false, code) : PdoLayout{};
  if (code != 0) return static_cast<std::uint16_t>(code);
  if (rx_.length() != sm2_length) return al_code::kInvalidOutputConfig;
  if (tx_.length() != sm3_length) return al_code::kInvalidInputConfig;
  if (get(0x1C32, 1) == 2) {
    // DC synchronous: SYNC0 must run, at the cycle the master announced in 1C32h:02.
    if (!sync0_active) return al_code::kInvalidDcSyncConfig;
    if (get(0x1C32, 2) != 0 && static_cast<std::uint32_t>(get(0x1C32, 2)) != sync0_cycle_ns) {
      return al_code::kDcInvalidSyncCycleTime;
    }
  }
  return 0;
}

void DriveApplication::power_up(rt::Nanos now) noexcept { drive_.power_up(now, static_cast<std::int8_t>(get(0x6060, 0))); }

void DriveApplication::on_sync0(rt::Nanos now, const std::uint8_t* outputs, std::uint8_t* inputs) noexcept {
  drivers::cia402::DriveTargets t;
  std::int8_t mode = static_cast<std::int8_t>(get(0x6060, 0));
  if (outputs != nullptr) {
    RawOutputs o;
    rx_.unpack(outputs, o);
    t.controlword = o.controlword;
    t.has_position = rx_.contains(PdoField::kTargetPosition);
    t.has_velocity = rx_.contains(PdoField::kTargetVelocity);
    t.has_torque = rx_.contains(PdoField::kTargetTorque);
    t.position_counts = o.target_position;
    t.velocity_counts_s = o.target_velocity;
    t.torque_permille = o.target_torque;
    if (rx_.contains(PdoField::kModeOfOperation)) mode = o.mode;
  }
  const drivers::cia402::DriveSample s = drive_.on_sync(now, outputs != nullptr ? &t : nullptr, mode, objects_);
  RawInputs in;
  in.statusword = s.statusword;
  in.mode_display = s.mode_display;
  in.position = s.position_counts;
  in.velocity = s.velocity_counts_s;
  in.torque = s.torque_permille;
  in.error_code = s.error_code;
  tx_.pack(in, inputs);
}

}  // namespace motion::ecatsim
