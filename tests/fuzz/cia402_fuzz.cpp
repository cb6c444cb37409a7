// libFuzzer target: the CiA 402 decoders and both state machines, fed arbitrary statusword and
// controlword streams. Invariants: decode(encode(s)) = s, the masks of docs/faults.md hold for every
// statusword, the master never issues a fault reset on its own, and the drive's statusword
// always decodes to the state it reports.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "drivers/cia402/device_state_machine.hpp"
#include "drivers/cia402/drive_state.hpp"

namespace cia = motion::drivers::cia402;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cia::DeviceStateMachine drive;
  drive.power_up_done();
  for (std::size_t i = 0; i + 2 < size; i += 3) {
    const auto word = static_cast<std::uint16_t>(data[i] | (data[i + 1] << 8));
    const std::uint8_t op = data[i + 2];

    const cia::DriveState s = cia::decode_state(word);
    if (cia::decode_state(cia::encode_state(s)) != s) std::abort();
    if ((word & 0x4F) == 0x08 && s != cia::DriveState::kFault) std::abort();
    if ((word & 0x6F) == 0x27 && s != cia::DriveState::kOperationEnabled) std::abort();
    if ((word & 0x4F) == 0x40 && s != cia::DriveState::kSwitchOnDisabled) std::abort();
    const auto goal = static_cast<cia::Goal>(op % 3);
    if ((cia::next_controlword(s, goal) & cia::controlword::kFaultReset) != 0) std::abort();

    switch (op >> 5) {
      case 0: drive.raise_fault(); break;
      case 1: drive.fault_reaction_done(); break;
      case 2: drive.quick_stop_done(); break;
      default: drive.on_controlword(word); break;
    }
    if (cia::decode_state(drive.statusword()) != drive.state()) std::abort();
  }
  return 0;
}
