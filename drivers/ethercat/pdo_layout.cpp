#include "drivers/ethercat/pdo_layout.hpp"

#include <cstdio>
#include <stdexcept>

namespace motion::drivers::ethercat {

using canopen::get_integer;
using canopen::put_integer;

PdoLayout PdoLayout::compile(const std::vector<std::pair<std::uint16_t, std::uint8_t>>& objects, bool rx,
                             const std::string& origin) {
  const char* dir = rx ? "RxPDO" : "TxPDO";
  if (objects.empty()) throw std::invalid_argument(origin + ": the " + std::string(dir) + " maps no object");
  if (objects.size() > kMaxEntries) {
    throw std::invalid_argument(origin + ": the " + std::string(dir) + " maps " + std::to_string(objects.size()) +
                                " objects, at most " + std::to_string(kMaxEntries));
  }
  PdoLayout l;
  for (const auto& [index, sub] : objects) {
    char name[24];
    std::snprintf(name, sizeof name, "%04Xh:%02Xh", index, sub);
    const canopen::PdoObject* o = canopen::find_pdo_object(index, sub);
    if (o == nullptr) throw std::invalid_argument(origin + ": object " + name + " cannot be mapped");
    if (o->rx != rx) {
      throw std::invalid_argument(origin + ": object " + name + " (" + o->name + ") belongs in the " +
                                  (o->rx ? "RxPDO" : "TxPDO"));
    }
    if (l.contains(o->field)) throw std::invalid_argument(origin + ": object " + name + " is mapped twice");
    l.slots_[l.count_++] = {o->field, l.length_, static_cast<std::uint8_t>(o->bits / 8), o->is_signed};
    l.length_ = static_cast<std::uint16_t>(l.length_ + o->bits / 8);
  }
  return l;
}

bool PdoLayout::contains(PdoField f) const noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    if (slots_[i].field == f) return true;
  }
  return false;
}

std::uint32_t PdoLayout::field_mask() const noexcept {
  std::uint32_t m = 0;
  for (std::size_t i = 0; i < count_; ++i) m |= canopen::field_bit(slots_[i].field);
  return m;
}

std::vector<std::uint32_t> PdoLayout::mapping_entries() const {
  std::vector<std::uint32_t> e;
  for (std::size_t i = 0; i < count_; ++i) {
    const canopen::PdoObject& o = canopen::pdo_object(slots_[i].field);
    e.push_back(canopen::encode_mapping(o.index, o.sub, o.bits));
  }
  return e;
}

void PdoLayout::pack(const RawOutputs& v, std::uint8_t* p) const noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    const Slot& s = slots_[i];
    std::int64_t x = 0;
    switch (s.field) {
      case PdoField::kControlword: x = v.controlword; break;
      case PdoField::kModeOfOperation: x = v.mode; break;
      case PdoField::kTargetPosition: x = v.target_position; break;
      case PdoField::kTargetVelocity: x = v.target_velocity; break;
      case PdoField::kTargetTorque: x = v.target_torque; break;
      default: break;
    }
    put_integer(p + s.offset, x, s.bytes);
  }
}

void PdoLayout::unpack(const std::uint8_t* p, RawInputs& v) const noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    const Slot& s = slots_[i];
    const std::int64_t x = get_integer(p + s.offset, s.bytes, s.is_signed);
    switch (s.field) {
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
}

void PdoLayout::pack(const RawInputs& v, std::uint8_t* p) const noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    const Slot& s = slots_[i];
    std::int64_t x = 0;
    switch (s.field) {
      case PdoField::kStatusword: x = v.statusword; break;
      case PdoField::kModeDisplay: x = v.mode_display; break;
      case PdoField::kPositionActual: x = v.position; break;
      case PdoField::kVelocityActual: x = v.velocity; break;
      case PdoField::kTorqueActual: x = v.torque; break;
      case PdoField::kErrorCode: x = v.error_code; break;
      case PdoField::kTimestamp: x = v.timestamp_us; break;
      default: break;
    }
    put_integer(p + s.offset, x, s.bytes);
  }
}

void PdoLayout::unpack(const std::uint8_t* p, RawOutputs& v) const noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    const Slot& s = slots_[i];
    const std::int64_t x = get_integer(p + s.offset, s.bytes, s.is_signed);
    switch (s.field) {
      case PdoField::kControlword: v.controlword = static_cast<std::uint16_t>(x); break;
      case PdoField::kModeOfOperation: v.mode = static_cast<std::int8_t>(x); break;
      case PdoField::kTargetPosition: v.target_position = static_cast<std::int32_t>(x); break;
      case PdoField::kTargetVelocity: v.target_velocity = static_cast<std::int32_t>(x); break;
      case PdoField::kTargetTorque: v.target_torque = static_cast<std::int16_t>(x); break;
      default: break;
    }
  }
}

}  // namespace motion::drivers::ethercat
