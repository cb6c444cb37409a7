#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "drivers/ethercat/al_state.hpp"
#include "drivers/ethercat/frame.hpp"
#include "tools/motion-ecat-sim/coe_server.hpp"
#include "tools/motion-ecat-sim/dc_clock.hpp"
#include "tools/motion-ecat-sim/drive_application.hpp"
#include "tools/motion-ecat-sim/sii_image.hpp"

namespace motion::ecatsim {

/// One simulated slave: an ESC as the master sees it on the wire — 64 KiB of registers and process
/// RAM, SII EEPROM access through 0x0502–0x050F, SyncManagers (mailbox and buffered), FMMUs, the AL
/// state machine with its status codes, the distributed clock (receive-time latches, system time,
/// drift loop, SYNC0) — with a CiA 402 drive application behind it. Datagrams execute in place as
/// the frame passes; what firmware would do after the frame (state changes, mailbox answers) runs in
/// after_frame().
class SimSlave {
 public:
  SimSlave(const SlaveIdentity& id, const drivers::cia402::DrivePlantParams& plant, double drift_ppm, rt::Nanos now);

  /// Executes one datagram passing this slave at host time `t` (its own arrival time) with the
  /// latch times the model gives: `return_t`, when the frame comes back through port 1 (0 when
  /// this slave closes the loop). Updates data, ADP and WKC in place.
  void process(drivers::ethercat::DatagramView& d, rt::Nanos t, rt::Nanos return_t) noexcept;
  /// Firmware work after a frame: AL control requests, mailbox messages.
  void after_frame(rt::Nanos now);
  /// Runs SYNC0 events up to `now` (logging each one's host time into `log`, if given).
  void run_sync0_until(rt::Nanos now, std::vector<rt::Nanos>* log);
  /// The process-data watchdog and other timers.
  void tick(rt::Nanos now);

  // fault injection
  void force_state(drivers::ethercat::AlState s, std::uint16_t al_code);
  void drive_fault(std::uint16_t emcy_code);
  bool ignore_logical = false;  ///< this slave does not take part in LRD/LWR/LRW (a wrong WKC)

  drivers::ethercat::AlState state() const noexcept { return state_; }
  std::uint16_t station() const noexcept;
  const DcClock& clock() const noexcept { return clock_; }
  const DriveApplication& application() const noexcept { return app_; }
  std::uint64_t sync0_count() const noexcept { return sync0_count_; }

 private:
  struct SyncManager {
    std::uint16_t start = 0, length = 0;
    std::uint8_t control = 0;
    bool enabled = false;
  };
  SyncManager sm(unsigned n) const noexcept;
  bool sm_active_for_process_data(unsigned n) const noexcept;
  /// Physical access to `len` bytes at `addr`; false when the ESC denies it (no WKC).
  bool read(std::uint16_t addr, std::uint8_t* out, std::uint16_t len, rt::Nanos t) noexcept;
  bool write(std::uint16_t addr, const std::uint8_t* in, std::uint16_t len, rt::Nanos t, rt::Nanos return_t) noexcept;
  void logical(drivers::ethercat::DatagramView& d, rt::Nanos t, bool do_read, bool do_write) noexcept;
  void set_al(drivers::ethercat::AlState s, std::uint16_t code, bool error) noexcept;
  void request_state(std::uint16_t control);
  void mailbox_send(std::vector<std::uint8_t> msg);
  void refill_mailbox_in() noexcept;

  std::array<std::uint8_t, 0x10000> mem_{};
  std::vector<std::uint16_t> sii_;
  DriveApplication app_;
  CoeServer coe_;
  DcClock clock_;
  drivers::ethercat::AlState state_ = drivers::ethercat::AlState::kInit;
  bool al_error_ = false;
  bool al_request_ = false;
  std::uint16_t al_control_ = 0;
  // mailbox
  bool mbx_out_full_ = false;  ///< SM0 holds a message the firmware has not read
  bool mbx_in_full_ = false;   ///< SM1 holds a message the master has not read
  std::deque<std::vector<std::uint8_t>> mbx_queue_;
  std::uint8_t mbx_counter_ = 0;
  // process data
  std::array<std::uint8_t, 256> outputs_{}, inputs_{};
  bool outputs_written_ = false;
  rt::Nanos last_output_write_ = 0;
  // distributed clock
  std::uint64_t next_sync0_ = 0;
  bool sync0_running_ = false;
  std::uint64_t sync0_count_ = 0;
  bool pending_emcy_ = false;
  std::uint16_t emcy_code_ = 0;
};

}  // namespace motion::ecatsim
