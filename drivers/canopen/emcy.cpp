#include "drivers/canopen/emcy.hpp"

namespace motion::drivers::canopen {

bool decode_emcy(const CanFrame& frame, Emergency& out) noexcept {
  if (frame.is_error() || frame.id <= cob::kEmcy || frame.id > cob::kEmcy + 127 || frame.len != 8) {
    return false;
  }
  out.node = cob::node_of(frame.id);
  out.error_code = static_cast<std::uint16_t>(read_le(&frame.data[0], 2));
  out.error_register = frame.data[2];
  for (std::size_t i = 0; i < 5; ++i) out.manufacturer[i] = frame.data[3 + i];
  out.raw = frame.data;
  return true;
}

CanFrame make_emcy(std::uint8_t node, std::uint16_t code, std::uint8_t error_register) noexcept {
  CanFrame f;
  f.id = cob::kEmcy + node;
  f.len = 8;
  write_le(&f.data[0], code, 2);
  f.data[2] = error_register;
  return f;
}

}  // namespace motion::drivers::canopen
