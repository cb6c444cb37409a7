#include "drivers/ethercat/coe_abort.hpp"

#include "drivers/canopen/sdo_abort.hpp"

namespace motion::drivers::ethercat {

const char* coe_abort_text(std::uint32_t code) noexcept {
  switch (code) {
    case coe_abort::kSubIndexZeroMustBeZero: return "sub-index cannot be written, sub-index 0 must be 0 for write access";
    case coe_abort::kCompleteAccessUnsupported: return "SDO complete access not supported";
    case coe_abort::kObjectExceedsMailbox: return "object length exceeds the mailbox size";
    case coe_abort::kMappedToRxPdo: return "object mapped to an RxPDO, SDO download blocked";
    case coe_abort::kParameterIncompatible: return "general parameter incompatibility";
    case coe_abort::kHardwareError: return "access failed due to a hardware error";
    case coe_abort::kValueTooHigh: return "value of parameter written too high";
    case coe_abort::kValueTooLow: return "value of parameter written too low";
    default: return canopen::sdo_abort_text(code);
  }
}

}  // namespace motion::drivers::ethercat
