// Every transition of the drive-side CiA 402 state machine, checked against a second
// implementation: the transition table of CiA 402 written out as data.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <map>
#include <utility>

#include "drivers/cia402/device_state_machine.hpp"
#include "drivers/cia402/drive_state.hpp"

namespace motion::drivers::cia402 {
namespace {

enum class Cmd { kNone, kShutdown, kSwitchOn, kSwitchOnEnable, kDisableVoltage, kQuickStop,
                 kFaultReset };

constexpr std::array<DriveState, 8> kAllStates = {
    DriveState::kNotReadyToSwitchOn, DriveState::kSwitchOnDisabled, DriveState::kReadyToSwitchOn,
    DriveState::kSwitchedOn,         DriveState::kOperationEnabled, DriveState::kQuickStopActive,
    DriveState::kFaultReactionActive, DriveState::kFault};

// The command-coding table of CiA 402 (bits 7, 3, 2, 1, 0). "Disable operation" has the same
// coding as "switch on" and "enable operation" the same as "switch on + enable".
Cmd classify(std::uint16_t prev, std::uint16_t cw) {
  if ((cw & 0x80) != 0) {
    // Bit 7 high: a rising edge is Fault reset; held high it masks every other command.
    return (prev & 0x80) == 0 ? Cmd::kFaultReset : Cmd::kNone;
  }
  const unsigned b0 = cw & 1u, b1 = (cw >> 1) & 1u, b2 = (cw >> 2) & 1u, b3 = (cw >> 3) & 1u;
  if (b1 == 0) return Cmd::kDisableVoltage;          // 0xxx xx0x
  if (b2 == 0) return Cmd::kQuickStop;               // 0xxx x01x
  if (b0 == 0) return Cmd::kShutdown;                // 0xxx x110
  return b3 == 0 ? Cmd::kSwitchOn : Cmd::kSwitchOnEnable;  // 0xxx 0111 / 0xxx 1111
}

// Transitions 2–12 and 15 of CiA 402 (quick stop option code 2: ramp, then Switch On Disabled).
const std::map<std::pair<DriveState, Cmd>, DriveState>& table() {
  using S = DriveState;
  static const std::map<std::pair<S, Cmd>, S> t = {
      {{S::kSwitchOnDisabled, Cmd::kShutdown}, S::kReadyToSwitchOn},          // 2
      {{S::kReadyToSwitchOn, Cmd::kSwitchOn}, S::kSwitchedOn},                // 3
      {{S::kReadyToSwitchOn, Cmd::kSwitchOnEnable}, S::kOperationEnabled},    // 3 + 4
      {{S::kReadyToSwitchOn, Cmd::kDisableVoltage}, S::kSwitchOnDisabled},    // 7
      {{S::kReadyToSwitchOn, Cmd::kQuickStop}, S::kSwitchOnDisabled},         // 7
      {{S::kSwitchedOn, Cmd::kSwitchOnEnable}, S::kOperationEnabled},         // 4
      {{S::kSwitchedOn, Cmd::kShutdown}, S::kReadyToSwitchOn},                // 6
      {{S::kSwitchedOn, Cmd::kDisableVoltage}, S::kSwitchOnDisabled},         // 10
      {{S::kSwitchedOn, Cmd::kQuickStop}, S::kSwitchOnDisabled},              // 10
      {{S::kOperationEnabled, Cmd::kSwitchOn}, S::kSwitchedOn},               // 5
      {{S::kOperationEnabled, Cmd::kShutdown}, S::kReadyToSwitchOn},          // 8
      {{S::kOperationEnabled, Cmd::kDisableVoltage}, S::kSwitchOnDisabled},   // 9
      {{S::kOperationEnabled, Cmd::kQuickStop}, S::kQuickStopActive},         // 11
      {{S::kQuickStopActive, Cmd::kDisableVoltage}, S::kSwitchOnDisabled},    // 12
      {{S::kFault, Cmd::kFaultReset}, S::kSwitchOnDisabled},                  // 15
  };
  return t;
}

DriveState reference_next(DriveState s, std::uint16_t prev, std::uint16_t cw) {
  const auto it = table().find({s, classify(prev, cw)});
  return it == table().end() ? s : it->second;  // every other command is illegal: no change
}

// Brings a fresh machine into `target`; with `bit7_high` the last controlword had bit 7 set.
DeviceStateMachine reach(DriveState target, bool bit7_high) {
  DeviceStateMachine m;
  const auto enable = [&m] {
    m.power_up_done();
    m.on_controlword(controlword::kShutdown);
    m.on_controlword(controlword::kSwitchOn);
    m.on_controlword(controlword::kEnableOperation);
  };
  switch (target) {
    case DriveState::kNotReadyToSwitchOn: break;
    case DriveState::kSwitchOnDisabled: m.power_up_done(); break;
    case DriveState::kReadyToSwitchOn:
      m.power_up_done();
      m.on_controlword(controlword::kShutdown);
      break;
    case DriveState::kSwitchedOn:
      m.power_up_done();
      m.on_controlword(controlword::kShutdown);
      m.on_controlword(controlword::kSwitchOn);
      break;
    case DriveState::kOperationEnabled: enable(); break;
    case DriveState::kQuickStopActive:
      enable();
      m.on_controlword(controlword::kQuickStop);
      break;
    case DriveState::kFaultReactionActive:
    case DriveState::kFault:
      enable();
      if (bit7_high) m.on_controlword(controlword::kFaultReset);  // masked: no change
      m.raise_fault();
      if (target == DriveState::kFault) m.fault_reaction_done();
      EXPECT_EQ(m.state(), target);
      return m;
  }
  if (bit7_high) m.on_controlword(controlword::kFaultReset);
  EXPECT_EQ(m.state(), target) << state_name(target);
  return m;
}

TEST(DeviceStateMachine, EveryControlwordFromEveryStateMatchesTheCia402Table) {
  int transitions = 0;
  for (const DriveState s : kAllStates) {
    for (const bool prev7 : {false, true}) {
      for (std::uint16_t cw = 0; cw <= 0xFF; ++cw) {
        DeviceStateMachine m = reach(s, prev7);
        const std::uint16_t prev = prev7 ? 0x80 : 0x0F;
        const DriveState expected = reference_next(s, prev, cw);
        EXPECT_EQ(m.on_controlword(cw), expected)
            << "from " << state_name(s) << " cw=0x" << std::hex << cw << " prev7=" << prev7;
        transitions += expected != s ? 1 : 0;
      }
    }
  }
  EXPECT_GT(transitions, 0);
}

TEST(DeviceStateMachine, UpperControlwordBitsDoNotChangeTheCommand) {
  // Bits 4–6, 8 (halt) and the manufacturer bits are mode-specific, never device control.
  for (const DriveState s : kAllStates) {
    for (std::uint16_t low = 0; low < 0x10; ++low) {
      for (const int high : {0x0010, 0x0070, 0x0100, 0xFF00}) {
        DeviceStateMachine a = reach(s, false);
        DeviceStateMachine b = reach(s, false);
        EXPECT_EQ(a.on_controlword(low), b.on_controlword(static_cast<std::uint16_t>(low | high)));
      }
    }
  }
}

TEST(DeviceStateMachine, FaultResetActsOnlyOnARisingEdge) {
  DeviceStateMachine m = reach(DriveState::kFault, true);  // bit 7 already high when it faulted
  EXPECT_EQ(m.on_controlword(0x0080), DriveState::kFault);  // held high: no edge
  EXPECT_EQ(m.on_controlword(0x0080), DriveState::kFault);
  EXPECT_EQ(m.on_controlword(0x0000), DriveState::kFault);  // falls
  EXPECT_EQ(m.on_controlword(0x0080), DriveState::kSwitchOnDisabled);  // rises: 15
  // Still high: Shutdown is masked until bit 7 falls.
  EXPECT_EQ(m.on_controlword(0x0086), DriveState::kSwitchOnDisabled);
  EXPECT_EQ(m.on_controlword(0x0006), DriveState::kReadyToSwitchOn);
}

TEST(DeviceStateMachine, ResetEdgeOutsideFaultChangesNothing) {
  for (const DriveState s : kAllStates) {
    if (s == DriveState::kFault) continue;
    DeviceStateMachine m = reach(s, false);
    EXPECT_EQ(m.on_controlword(controlword::kFaultReset), s) << state_name(s);
  }
}

TEST(DeviceStateMachine, InternalEventsActOnlyInTheirState) {
  for (const DriveState s : kAllStates) {
    {
      DeviceStateMachine m = reach(s, false);
      m.power_up_done();  // 1
      EXPECT_EQ(m.state(), s == DriveState::kNotReadyToSwitchOn ? DriveState::kSwitchOnDisabled : s);
    }
    {
      DeviceStateMachine m = reach(s, false);
      m.raise_fault();  // 13, from every state but Fault itself
      EXPECT_EQ(m.state(), s == DriveState::kFault ? DriveState::kFault
                                                   : DriveState::kFaultReactionActive);
    }
    {
      DeviceStateMachine m = reach(s, false);
      m.fault_reaction_done();  // 14
      EXPECT_EQ(m.state(), s == DriveState::kFaultReactionActive ? DriveState::kFault : s);
    }
    {
      DeviceStateMachine m = reach(s, false);
      m.quick_stop_done();  // end of the quick-stop ramp (option 2)
      EXPECT_EQ(m.state(), s == DriveState::kQuickStopActive ? DriveState::kSwitchOnDisabled : s);
    }
  }
}

TEST(DeviceStateMachine, StatuswordDecodesBackToItsStateWithTheFaultsMasks) {
  for (const DriveState s : kAllStates) {
    const DeviceStateMachine m = reach(s, false);
    for (const int extra_int : {0x0000, 0x0400, 0x0800, 0x1000, 0xF000}) {
      const auto extra = static_cast<std::uint16_t>(extra_int);
      const std::uint16_t sw = m.statusword(extra);
      EXPECT_EQ(decode_state(sw), s) << state_name(s) << " extra=" << extra;
      EXPECT_EQ((sw & extra), extra);
      EXPECT_NE(sw & statusword::kRemote, 0);
      EXPECT_EQ((sw & 0x4F) == 0x08, s == DriveState::kFault);
      EXPECT_EQ((sw & 0x4F) == 0x0F, s == DriveState::kFaultReactionActive);
      EXPECT_EQ((sw & 0x6F) == 0x07, s == DriveState::kQuickStopActive);
      EXPECT_EQ((sw & 0x6F) == 0x27, s == DriveState::kOperationEnabled);
      EXPECT_EQ((sw & 0x4F) == 0x40, s == DriveState::kSwitchOnDisabled);
    }
  }
}

TEST(DeviceStateMachine, ExtraBitsCannotForgeAState) {
  // A caller's extra bits (e.g. a quirk profile) must not alter bits 0–3, 5, 6.
  const DeviceStateMachine m = reach(DriveState::kSwitchOnDisabled, false);
  EXPECT_EQ(decode_state(m.statusword(0x000F)), DriveState::kSwitchOnDisabled);
}

TEST(DeviceStateMachine, PowerStageIsOnOnlyWhileTorqueIsProduced) {
  for (const DriveState s : kAllStates) {
    const DeviceStateMachine m = reach(s, false);
    const bool expected = s == DriveState::kOperationEnabled || s == DriveState::kQuickStopActive ||
                          s == DriveState::kFaultReactionActive;
    EXPECT_EQ(m.power_stage_on(), expected) << state_name(s);
  }
}

TEST(DecodeState, EveryStatuswordDecodesByTheMasks) {
  for (std::uint32_t sw = 0; sw <= 0xFFFF; ++sw) {
    const auto w = static_cast<std::uint16_t>(sw);
    const DriveState s = decode_state(w);
    switch (s) {
      case DriveState::kSwitchOnDisabled: EXPECT_EQ(w & 0x4F, 0x40); break;
      case DriveState::kFault: EXPECT_EQ(w & 0x4F, 0x08); break;
      case DriveState::kFaultReactionActive: EXPECT_EQ(w & 0x4F, 0x0F); break;
      case DriveState::kReadyToSwitchOn: EXPECT_EQ(w & 0x6F, 0x21); break;
      case DriveState::kSwitchedOn: EXPECT_EQ(w & 0x6F, 0x23); break;
      case DriveState::kOperationEnabled: EXPECT_EQ(w & 0x6F, 0x27); break;
      case DriveState::kQuickStopActive: EXPECT_EQ(w & 0x6F, 0x07); break;
      case DriveState::kNotReadyToSwitchOn: break;  // 0x00 and every undefined pattern
    }
    if ((w & 0x4F) == 0x00) {
      EXPECT_EQ(s, DriveState::kNotReadyToSwitchOn);
    }
  }
  for (const DriveState s : kAllStates) EXPECT_EQ(decode_state(encode_state(s)), s);
}

// Master side: the controlword sequence must walk the reference table to the goal.
TEST(NextControlword, EnableWalksSwitchOnDisabledToOperationEnabledInThreeSteps) {
  for (const DriveState start : {DriveState::kSwitchOnDisabled, DriveState::kReadyToSwitchOn,
                                 DriveState::kSwitchedOn, DriveState::kOperationEnabled}) {
    DriveState s = start;
    std::uint16_t prev = 0;
    for (int i = 0; i < 3; ++i) {
      const std::uint16_t cw = next_controlword(s, Goal::kEnabled);
      s = reference_next(s, prev, cw);
      prev = cw;
    }
    EXPECT_EQ(s, DriveState::kOperationEnabled) << state_name(start);
  }
}

TEST(NextControlword, NeverResetsAFaultAndNeverLeavesFaultOrNotReady) {
  for (const DriveState s : kAllStates) {
    for (const Goal g : {Goal::kDisabled, Goal::kEnabled, Goal::kQuickStop}) {
      const std::uint16_t cw = next_controlword(s, g);
      EXPECT_EQ(cw & controlword::kFaultReset, 0) << state_name(s);
      if (s == DriveState::kFault || s == DriveState::kNotReadyToSwitchOn ||
          s == DriveState::kFaultReactionActive) {
        EXPECT_EQ(reference_next(s, 0, cw), s);
      }
    }
  }
}

TEST(NextControlword, DisableReachesSwitchOnDisabledFromEveryPoweredState) {
  for (const DriveState s : {DriveState::kReadyToSwitchOn, DriveState::kSwitchedOn,
                             DriveState::kOperationEnabled, DriveState::kQuickStopActive}) {
    EXPECT_EQ(reference_next(s, 0, next_controlword(s, Goal::kDisabled)),
              DriveState::kSwitchOnDisabled);
  }
}

TEST(NextControlword, QuickStopFromOperationEnabledEntersQuickStopActiveAndHoldsIt) {
  DeviceStateMachine m = reach(DriveState::kOperationEnabled, false);
  m.on_controlword(next_controlword(m.state(), Goal::kQuickStop));
  EXPECT_EQ(m.state(), DriveState::kQuickStopActive);
  m.on_controlword(next_controlword(m.state(), Goal::kQuickStop));
  EXPECT_EQ(m.state(), DriveState::kQuickStopActive);  // the ramp runs until the drive ends it
  m.quick_stop_done();
  m.on_controlword(next_controlword(m.state(), Goal::kQuickStop));
  EXPECT_EQ(m.state(), DriveState::kSwitchOnDisabled);
}

TEST(NextControlword, QuickStopElsewhereRemovesPowerWithoutEnabling) {
  for (const DriveState s : {DriveState::kSwitchOnDisabled, DriveState::kReadyToSwitchOn,
                             DriveState::kSwitchedOn}) {
    const DriveState n = reference_next(s, 0, next_controlword(s, Goal::kQuickStop));
    EXPECT_EQ(n, DriveState::kSwitchOnDisabled) << state_name(s);
  }
}

}  // namespace
}  // namespace motion::drivers::cia402
