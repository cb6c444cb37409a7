#include "drivers/canopen/can_error.hpp"

#include <linux/can/error.h>

namespace motion::drivers::canopen {

bool decode_can_error(const CanFrame& frame, CanErrorInfo& out) noexcept {
  if (!frame.is_error()) return false;
  out = CanErrorInfo{};
  const std::uint32_t cls = frame.id;
  out.bus_off = (cls & CAN_ERR_BUSOFF) != 0;
  out.restarted = (cls & CAN_ERR_RESTARTED) != 0;
  if ((cls & CAN_ERR_CRTL) != 0 && frame.len >= 2) {
    const std::uint8_t c = frame.data[1];
    out.error_passive = (c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0;
    out.warning = (c & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0;
    out.back_to_active = (c & CAN_ERR_CRTL_ACTIVE) != 0;
  }
  out.other = (cls & ~static_cast<std::uint32_t>(CAN_ERR_BUSOFF | CAN_ERR_RESTARTED | CAN_ERR_CRTL)) != 0;
  return true;
}

CanFrame make_can_error(bool bus_off, bool error_passive) noexcept {
  CanFrame f;
  f.flags = CanFrame::kError;
  f.len = CAN_ERR_DLC;
  if (bus_off) f.id |= CAN_ERR_BUSOFF;
  if (error_passive) {
    f.id |= CAN_ERR_CRTL;
    f.data[1] = CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE;
  }
  return f;
}

}  // namespace motion::drivers::canopen
