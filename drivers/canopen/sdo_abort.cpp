#include "drivers/canopen/sdo_abort.hpp"

namespace motion::drivers::canopen {

const char* sdo_abort_text(std::uint32_t code) noexcept {
  switch (code) {
    case sdo_abort::kNone: return "no error";
    case sdo_abort::kToggleBit: return "toggle bit not alternated";
    case sdo_abort::kTimeout: return "SDO protocol timed out";
    case sdo_abort::kBadCommand: return "client/server command specifier not valid";
    case sdo_abort::kOutOfMemory: return "out of memory";
    case sdo_abort::kUnsupportedAccess: return "unsupported access to an object";
    case sdo_abort::kWriteOnly: return "attempt to read a write-only object";
    case sdo_abort::kReadOnly: return "attempt to write a read-only object";
    case sdo_abort::kNoObject: return "object does not exist in the object dictionary";
    case sdo_abort::kNotMappable: return "object cannot be mapped to the PDO";
    case sdo_abort::kPdoTooLong: return "number and length of mapped objects exceed the PDO length";
    case sdo_abort::kLengthMismatch: return "data type does not match, length does not match";
    case sdo_abort::kLengthTooHigh: return "data type does not match, length too high";
    case sdo_abort::kLengthTooLow: return "data type does not match, length too low";
    case sdo_abort::kNoSubIndex: return "sub-index does not exist";
    case sdo_abort::kInvalidValue: return "invalid value for parameter";
    case sdo_abort::kGeneral: return "general error";
    case sdo_abort::kCannotStore: return "data cannot be transferred or stored";
    case sdo_abort::kDeviceState: return "data cannot be transferred in the present device state";
    default: return "unknown abort code";
  }
}

}  // namespace motion::drivers::canopen
