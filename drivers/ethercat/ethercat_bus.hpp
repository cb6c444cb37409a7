#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/bus.hpp"
#include "drivers/ethercat/al_state.hpp"
#include "drivers/ethercat/dc_lock.hpp"
#include "drivers/ethercat/ecat_port.hpp"
#include "drivers/ethercat/ethercat_bus_params.hpp"
#include "drivers/ethercat/frame.hpp"
#include "drivers/ethercat/mailbox_client.hpp"
#include "drivers/ethercat/pdo_layout.hpp"
#include "drivers/ethercat/sii.hpp"
#include "rt/event_sink.hpp"
#include "rt/steered_clock.hpp"

namespace motion::drivers::ethercat {

/// How far the cycle has brought the segment. PRE-OP is where activate() leaves it; the cycle
/// starts SYNC0 at one of its own t_k, then requests SAFE-OP and, once the master is locked to the
/// reference clock, OP.
enum class StartupPhase : std::uint8_t {
  kPreOp,            ///< configured, no cycle run yet
  kSync0Requested,   ///< SYNC0 start time and cycle written in the cycle's frame
  kSafeOpRequested,  ///< AL control = SAFE-OP sent, waiting for every slave
  kSafeOp,           ///< inputs valid; waiting for the DC lock
  kOpRequested,      ///< AL control = OP sent
  kOperational,      ///< every slave in OP: outputs act
  kFailed,           ///< a slave refused a state or a step timed out (see events)
};
const char* startup_phase_name(StartupPhase p) noexcept;

/// What bring-up learnt about one slave.
struct EthercatSlave {
  std::uint16_t position = 0;
  std::uint16_t station = 0;  ///< configured station address
  SiiInfo sii;
  MailboxLayout mailbox;
  std::uint16_t sm2_start = 0, sm3_start = 0;  ///< process data SyncManagers
  rt::Nanos dc_delay_ns = 0;
  std::uint64_t dc_offset = 0;
  std::int64_t dc_difference_ns = 0;  ///< 0x092C after the static drift compensation
};

/// Figures for reports; read after the cycle has stopped, or from the loop thread.
struct EthercatDiagnostics {
  std::uint64_t frames_sent = 0, frames_returned = 0, frames_lost = 0, foreign_frames = 0;
  std::array<std::uint64_t, kFrameErrorCount> bad_frames{};
  std::uint64_t wkc_errors = 0;
  std::uint32_t lost_in_row = 0, wkc_errors_in_row = 0, max_lost_in_row = 0;
  std::uint64_t emergencies = 0, mailbox_reads = 0;
  std::uint16_t last_emergency_code = 0;
  std::array<std::uint16_t, kMaxAxes> al_status{}, al_code{};
  bool lost_fault = false, wkc_fault = false, state_fault = false, link_down = false;
  rt::Nanos sync0_start_ns = 0;  ///< system time of the first SYNC0
  std::uint64_t op_cycle = 0;    ///< cycle at which every slave was in OP
  /// Times |ε| reached dc_lock_threshold_ns in OP after being below it: the lock pulled in again.
  std::uint64_t dc_lock_restarts = 0;
  double rate_ppm = 0.0;         ///< the lock's frequency estimate: master time base against CLOCK_MONOTONIC
  double initial_rate_ppm = 0.0; ///< the reference clock's rate estimated during set-up
};

/// An EtherCAT master on an EcatPort, implementing Bus for CiA 402 drives over CoE.
/// The constructor validates the parameters (throws std::invalid_argument naming the axis' config
/// origin). activate() scans the segment, assigns station addresses, reads each SII and refuses a
/// slave whose identity does not match (named by position), sets up the mailboxes, goes to
/// PRE-OP, writes the PDO mapping and assignment by SDO, configures SyncManagers and FMMUs for the
/// process image, measures the DC propagation delays, writes the system time offsets and runs the
/// static drift compensation, and locks `time_base` (if given) to the reference clock; it throws
/// std::runtime_error before anything moves. Each cycle then exchanges one frame: FRMW of the
/// reference clock's system time, one LRW of the process image, each slave's AL status, and what
/// start-up or a full mailbox needs. receive() and transmit() are RT-safe and allocation-free.
class EthercatBus final : public Bus {
 public:
  /// `time_base`: the clock the RT loop sleeps on, steered to the reference clock (null: measure
  /// the phase error only). `mono`: CLOCK_MONOTONIC (null) or simulated time for tests.
  EthercatBus(const EthercatBusParams& params, std::unique_ptr<EcatPort> port, rt::SteeredClock* time_base = nullptr,
              rt::Clock* mono = nullptr);
  ~EthercatBus() override;

  const std::string& name() const noexcept override { return params_.name; }
  std::size_t axis_count() const noexcept override { return axis_count_; }
  void activate() override;
  void deactivate() noexcept override;
  BusStatus receive(rt::Nanos t_k, ProcessImage& image, EventSink& events) noexcept override;
  BusStatus transmit(rt::Nanos t_k, const ProcessImage& image, EventSink& events) noexcept override;

  /// Clears latched frame / working-counter / link faults: the explicit reset command. RT-safe.
  void acknowledge_faults() noexcept override { ack_requested_.store(true, std::memory_order_relaxed); }
  /// Frames, working counters, AL states and the DC phase error of OP (ethercat_diagnostics.cpp).
  void fill_diagnostics(rt::BusDiagnostics& out) const noexcept override;

  StartupPhase phase() const noexcept { return phase_; }
  bool operational() const noexcept { return phase_ == StartupPhase::kOperational; }
  const EthercatDiagnostics& diagnostics() const noexcept { return diag_; }
  const DcMasterLock& dc_lock() const noexcept { return lock_; }
  DcMasterLock& dc_lock() noexcept { return lock_; }
  const EthercatSlave& slave(std::size_t axis) const noexcept { return slaves_[axis]; }
  const EthercatBusParams& params() const noexcept { return params_; }
  EcatPort& port() noexcept { return *port_; }
  /// CLOCK_MONOTONIC instant of a master time (identity without a time base). RT-safe.
  rt::Nanos mono_of(rt::Nanos master) const noexcept;

  /// SDO access to an axis' drive outside the cycle (before the loop runs or after it stopped). Non-RT.
  std::uint64_t sdo_read(std::size_t axis, std::uint16_t index, std::uint8_t sub);
  void sdo_write(std::size_t axis, std::uint16_t index, std::uint8_t sub, std::uint64_t value, std::size_t bytes);
  std::vector<std::uint8_t> sdo_upload(std::size_t axis, std::uint16_t index, std::uint8_t sub);
  void sdo_download(std::size_t axis, std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& data);

  /// The mapping used when an axis gives none. Pure.
  static std::vector<std::pair<std::uint16_t, std::uint8_t>> default_rx_objects(OperatingMode mode);
  static std::vector<std::pair<std::uint16_t, std::uint8_t>> default_tx_objects(OperatingMode mode);

 private:
  struct Axis {
    PdoLayout rx, tx;
    std::uint32_t out_offset = 0, in_offset = 0, status_offset = 0;  ///< in the process image
    cia402::AxisScaling scaling;
    RawInputs in{};
    bool has_data = false;
    bool fault_reported = false;
    bool mailbox_full = false;
  };
  /// What each datagram of the frame in flight is for, so its return can be checked.
  enum class Slot : std::uint8_t { kDc, kImage, kAlStatus, kSyncStop, kSyncStart, kSyncCycle, kSyncActivate, kAlControl, kMailbox };
  struct Sent {
    Slot slot;
    std::uint8_t axis;
  };

  // bring-up (ethercat_bringup.cpp)
  void scan_and_address();
  void read_slave_information(std::size_t i);
  void request_state(AlState s);
  void configure_mailbox(std::size_t i);
  void configure_pdos(std::size_t i);
  void configure_process_data(std::size_t i);
  void configure_dc();

  // cycle (ethercat_cycle.cpp)
  void process_frame(const ParsedFrame& f, EventSink& events) noexcept;
  void advance_startup(rt::Nanos t_k, EventSink& events) noexcept;
  void fail_startup(int axis, EventSink& events) noexcept;
  void track_dc_lock() noexcept;
  std::uint16_t expected_image_wkc() const noexcept;

  EthercatBusParams params_;
  std::unique_ptr<EcatPort> port_;
  rt::SteeredClock* time_base_;
  rt::MonotonicClock own_mono_;
  rt::Clock* mono_;
  std::size_t axis_count_ = 0;
  std::array<Axis, kMaxAxes> axes_{};
  std::vector<EthercatSlave> slaves_;
  std::uint32_t image_bytes_ = 0, out_bytes_ = 0;
  std::unique_ptr<Transport> transport_;
  DcMasterLock lock_;
  EthercatDiagnostics diag_;

  // the frame in flight
  FrameBuilder tx_;
  std::array<std::uint8_t, kMaxFrameBytes> rx_{};
  std::array<std::uint8_t, kMaxDatagramData> image_{};
  std::array<Sent, ParsedFrame::kMaxDatagrams> sent_{};
  std::size_t sent_count_ = 0;
  bool in_flight_ = false;
  std::uint8_t frame_index_ = 0;
  rt::Nanos tx_mono_ = 0, tx_master_ = 0, last_dc_mono_ = 0;
  bool returned_ = false;
  bool fresh_ = false;
  rt::Nanos rx_master_ = 0;

  StartupPhase phase_ = StartupPhase::kPreOp;
  bool sync_confirmed_ = false;
  bool al_request_pending_ = false;
  AlState al_request_ = AlState::kNone;
  std::uint64_t cycle_ = 0, phase_deadline_ = 0;
  std::uint32_t locked_cycles_ = 0;
  bool dc_locked_ = false;  ///< in OP: |ε| below the lock threshold at the last sample
  bool activated_ = false;
  std::atomic<bool> ack_requested_{false};  // relaxed: a lone flag, no data published behind it
};

}  // namespace motion::drivers::ethercat
