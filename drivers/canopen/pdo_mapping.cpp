#include "drivers/canopen/pdo_mapping.hpp"

#include <stdexcept>

namespace motion::drivers::canopen {
namespace {

constexpr std::array<PdoObject, static_cast<std::size_t>(PdoField::kFieldCount)> kObjects = {{
    {0x6040, 0, 16, false, true, PdoField::kControlword, "controlword 6040h"},
    {0x6060, 0, 8, true, true, PdoField::kModeOfOperation, "modes of operation 6060h"},
    {0x607A, 0, 32, true, true, PdoField::kTargetPosition, "target position 607Ah"},
    {0x60FF, 0, 32, true, true, PdoField::kTargetVelocity, "target velocity 60FFh"},
    {0x6071, 0, 16, true, true, PdoField::kTargetTorque, "target torque 6071h"},
    {0x6041, 0, 16, false, false, PdoField::kStatusword, "statusword 6041h"},
    {0x6061, 0, 8, true, false, PdoField::kModeDisplay, "modes of operation display 6061h"},
    {0x6064, 0, 32, true, false, PdoField::kPositionActual, "position actual value 6064h"},
    {0x606C, 0, 32, true, false, PdoField::kVelocityActual, "velocity actual value 606Ch"},
    {0x6077, 0, 16, true, false, PdoField::kTorqueActual, "torque actual value 6077h"},
    {0x603F, 0, 16, false, false, PdoField::kErrorCode, "error code 603Fh"},
    {0x1013, 0, 32, false, false, PdoField::kTimestamp, "high resolution time stamp 1013h"},
}};

std::string hex4(std::uint16_t v) {
  static const char* d = "0123456789ABCDEF";
  std::string s(4, '0');
  for (int i = 3; i >= 0; --i) {
    s[static_cast<std::size_t>(i)] = d[v & 0xF];
    v = static_cast<std::uint16_t>(v >> 4);
  }
  return s + "h";
}

}  // namespace

const PdoObject* find_pdo_object(std::uint16_t index, std::uint8_t sub) noexcept {
  for (const auto& o : kObjects) {
    if (o.index == index && o.sub == sub) return &o;
  }
  return nullptr;
}

const PdoObject& pdo_object(PdoField field) noexcept { return kObjects[static_cast<std::size_t>(field)]; }

void put_integer(std::uint8_t* p, std::int64_t value, int bytes) noexcept {
  auto u = static_cast<std::uint64_t>(value);
  for (int i = 0; i < bytes; ++i) {
    p[i] = static_cast<std::uint8_t>(u & 0xFF);
    u >>= 8;
  }
}

std::int64_t get_integer(const std::uint8_t* p, int bytes, bool is_signed) noexcept {
  std::uint64_t u = 0;
  for (int i = bytes - 1; i >= 0; --i) u = (u << 8) | p[i];
  if (is_signed && bytes < 8 && (u & (std::uint64_t{1} << (8 * bytes - 1))) != 0) {
    u |= ~std::uint64_t{0} << (8 * bytes);
  }
  return static_cast<std::int64_t>(u);
}

PdoMap PdoMap::compile(const std::vector<std::pair<std::uint16_t, std::uint8_t>>& objects, bool rx,
                       const std::string& origin) {
  PdoMap m;
  if (objects.empty()) {
    throw std::invalid_argument(origin + ": a PDO maps at least one object");
  }
  if (objects.size() > kMaxEntries) {
    throw std::invalid_argument(origin + ": a PDO maps at most 8 objects");
  }
  unsigned bits = 0;
  for (const auto& [index, sub] : objects) {
    const PdoObject* o = find_pdo_object(index, sub);
    if (o == nullptr) {
      throw std::invalid_argument(origin + ": object " + hex4(index) + " sub " + std::to_string(sub) +
                                  " cannot be mapped");
    }
    if (o->rx != rx) {
      throw std::invalid_argument(origin + ": " + o->name + " belongs in a " + (o->rx ? "RPDO" : "TPDO"));
    }
    if (m.contains(o->field)) {
      throw std::invalid_argument(origin + ": " + o->name + " is mapped twice");
    }
    bits += o->bits;
    if (bits > 64) {
      throw std::invalid_argument(origin + ": the mapped objects need " + std::to_string(bits) +
                                  "+ bits, a CAN frame holds 64 (8 bytes)");
    }
    m.slots_[m.count_++] = Slot{o->field, static_cast<std::uint8_t>((bits - o->bits) / 8),
                                static_cast<std::uint8_t>(o->bits / 8), o->is_signed};
  }
  m.length_ = static_cast<std::uint8_t>(bits / 8);
  return m;
}

bool PdoMap::contains(PdoField f) const noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    if (slots_[i].field == f) return true;
  }
  return false;
}

std::vector<std::uint32_t> PdoMap::mapping_entries() const {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < count_; ++i) {
    const PdoObject& o = pdo_object(slots_[i].field);
    out.push_back(encode_mapping(o.index, o.sub, o.bits));
  }
  return out;
}

namespace {

std::int64_t output_value(const RawOutputs& v, PdoField f) noexcept {
  switch (f) {
    case PdoField::kControlword: return v.controlword;
    case PdoField::kModeOfOperation: return v.mode;
    case PdoField::kTargetPosition: return v.target_position;
    case PdoField::kTargetVelocity: return v.target_velocity;
    case PdoField::kTargetTorque: return v.target_torque;
    default: return 0;
  }
}

std::int64_t input_value(const RawInputs& v, PdoField f) noexcept {
  switch (f) {
    case PdoField::kStatusword: return v.statusword;
    case PdoField::kModeDisplay: return v.mode_display;
    case PdoField::kPositionActual: return v.position;
    case PdoField::kVelocityActual: return v.velocity;
    case PdoField::kTorqueActual: return v.torque;
    case PdoField::kErrorCode: return v.error_code;
    case PdoField::kTimestamp: return v.timestamp_us;
    default: return 0;
  }
}

// The decoded value has exactly the object's width, so each narrowing below is exact.
void set_output(RawOutputs& v, PdoField f, std::int64_t x) noexcept {
  switch (f) {
    case PdoField::kControlword: v.controlword = static_cast<std::uint16_t>(x); break;
    case PdoField::kModeOfOperation: v.mode = static_cast<std::int8_t>(x); break;
    case PdoField::kTargetPosition: v.target_position = static_cast<std::int32_t>(x); break;
    case PdoField::kTargetVelocity: v.target_velocity = static_cast<std::int32_t>(x); break;
    case PdoField::kTargetTorque: v.target_torque = static_cast<std::int16_t>(x); break;
    default: break;
  }
}

void set_input(RawInputs& v, PdoField f, std::int64_t x) noexcept {
  switch (f) {
    case PdoField::kStatusword: v.statusword = static_cast<std::uint16_t>(x); break;
    case PdoField::kModeDisplay: v.mode_display = static_cast<std::int8_t>(x); break;
    case PdoField::kPositionActual: v.position = static_cast<std::int32_t>(x); break;
    case PdoField::kVelocityActual: v.velocity = static_cast<std::int32_t>(x); break;
    case PdoField::kTorqueActual: v.torque = static_cast<std::int16_t>(x); break;
    case PdoField::kErrorCode: v.error_code = static_cast<std::uint16_t>(x); break;
    case PdoField::kTimestamp: v.timestamp_us = static_cast<std::uint32_t>(x); break;
    default: break;
  }
}

}  // namespace

void PdoMap::pack(const RawOutputs& v, CanFrame& frame) const noexcept {
  frame.len = length_;
  frame.data = {};
  for (std::size_t i = 0; i < count_; ++i) {
    const Slot& s = slots_[i];
    put_integer(&frame.data[s.offset], output_value(v, s.field), s.bytes);
  }
}

void PdoMap::pack(const RawInputs& v, CanFrame& frame) const noexcept {
  frame.len = length_;
  frame.data = {};
  for (std::size_t i = 0; i < count_; ++i) {
    const Slot& s = slots_[i];
    put_integer(&frame.data[s.offset], input_value(v, s.field), s.bytes);
  }
}

bool PdoMap::unpack(const CanFrame& frame, RawInputs& v) const noexcept {
  if (frame.len != length_ || frame.is_error() || frame.is_rtr()) return false;  // an RTR has no data
  for (std::size_t i = 0; i < count_; ++i) {
    const Slot& s = slots_[i];
    set_input(v, s.field, get_integer(&frame.data[s.offset], s.bytes, s.is_signed));
  }
  return true;
}

bool PdoMap::unpack(const CanFrame& frame, RawOutputs& v) const noexcept {
  if (frame.len != length_ || frame.is_error() || frame.is_rtr()) return false;  // an RTR has no data
  for (std::size_t i = 0; i < count_; ++i) {
    const Slot& s = slots_[i];
    set_output(v, s.field, get_integer(&frame.data[s.offset], s.bytes, s.is_signed));
  }
  return true;
}

void check_mapping_for_mode(const std::vector<PdoMap>& rpdos, const std::vector<PdoMap>& tpdos,
                            OperatingMode mode, const std::string& origin) {
  if (rpdos.size() > 4 || tpdos.size() > 4) {
    throw std::invalid_argument(origin + ": at most 4 RPDOs and 4 TPDOs per node");
  }
  const auto mask = [](const std::vector<PdoMap>& maps) {
    std::uint32_t m = 0;
    for (const auto& map : maps) {
      for (std::size_t i = 0; i < map.count(); ++i) m |= field_bit(map.slot(i).field);
    }
    return m;
  };
  check_fields_for_mode(mask(rpdos), mask(tpdos), mode, origin);
}

void check_fields_for_mode(std::uint32_t rx_fields, std::uint32_t tx_fields, OperatingMode mode,
                           const std::string& origin) {
  std::vector<PdoField> need_rx = {PdoField::kControlword};
  std::vector<PdoField> need_tx = {PdoField::kStatusword, PdoField::kPositionActual};
  switch (mode) {
    case OperatingMode::kCyclicSyncPosition: need_rx.push_back(PdoField::kTargetPosition); break;
    case OperatingMode::kCyclicSyncVelocity:
      need_rx.push_back(PdoField::kTargetVelocity);
      need_tx.push_back(PdoField::kVelocityActual);
      break;
    case OperatingMode::kCyclicSyncTorque:
      need_rx.push_back(PdoField::kTargetTorque);
      need_tx.push_back(PdoField::kVelocityActual);
      break;
    case OperatingMode::kNone:
      throw std::invalid_argument(origin + ": the mode must be csp, csv or cst");
  }
  std::string missing;
  for (const PdoField f : need_rx) {
    if ((rx_fields & field_bit(f)) == 0) missing += std::string(missing.empty() ? "" : ", ") + pdo_object(f).name + " (RPDO)";
  }
  for (const PdoField f : need_tx) {
    if ((tx_fields & field_bit(f)) == 0) missing += std::string(missing.empty() ? "" : ", ") + pdo_object(f).name + " (TPDO)";
  }
  if (!missing.empty()) {
    throw std::invalid_argument(origin + ": the mapping lacks " + missing + " needed in this mode");
  }
}

}  // namespace motion::drivers::canopen
