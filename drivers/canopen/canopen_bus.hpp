#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "drivers/bus.hpp"
#include "drivers/canopen/bus_load.hpp"
#include "drivers/canopen/can_port.hpp"
#include "drivers/canopen/canopen_bus_params.hpp"
#include "drivers/canopen/clock_sync.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/pdo_mapping.hpp"

namespace motion::drivers::canopen {

/// Per-axis figures for reports, readable once the cycle has stopped (or from the RT thread).
struct CanOpenAxisDiagnostics {
  std::uint64_t tpdos = 0;
  std::uint64_t bad_frames = 0;
  std::uint64_t emergencies = 0;
  std::uint16_t last_emcy_code = 0;
  bool lost = false;          ///< heartbeat lost, node reset itself, or bus-off
  bool stale = false;
  bool frame_fault = false;
  double sync_error_ns = 0.0;
  double drift_ppm = 0.0;
  double offset_ns = 0.0;
  std::size_t sync_samples = 0;
};

/// A CANopen master over a CanPort, implementing Bus for CiA 402 drives.
/// The constructor validates the parameters (mapping vs. mode, bus load) and throws
/// std::invalid_argument with the config origin; activate() resets, boots, configures by SDO and
/// starts the nodes, throwing std::runtime_error when a node never boots. In the cycle,
/// receive() drains TPDOs, EMCY, heartbeats and error frames and transmit() sends the RPDOs,
/// then SYNC, then the master heartbeat when due — both RT-safe, non-blocking, allocation-free.
class CanOpenBus final : public Bus {
 public:
  CanOpenBus(const CanOpenBusParams& params, std::unique_ptr<CanPort> port);

  const std::string& name() const noexcept override { return params_.name; }
  std::size_t axis_count() const noexcept override { return axis_count_; }
  void activate() override;
  void deactivate() noexcept override;
  BusStatus receive(rt::Nanos t_k, ProcessImage& image, EventSink& events) noexcept override;
  BusStatus transmit(rt::Nanos t_k, const ProcessImage& image, EventSink& events) noexcept override;

  /// Clears latched bus-off / lost / stale / frame faults: the explicit reset command. The
  /// drives stay as they are (no re-enable). RT-safe (called from the cycle on a reset command).
  void acknowledge_faults() noexcept override { ack_requested_.store(true, std::memory_order_relaxed); }

  const CanOpenAxisDiagnostics& diagnostics(std::size_t axis) const noexcept { return axes_[axis].diag; }
  /// What applies of the common block: TPDOs received and frames dropped (no frames to lose, no
  /// working counter, no distributed clocks; heartbeats speak for the nodes' states in events).
  void fill_diagnostics(rt::BusDiagnostics& out) const noexcept override;
  const BusLoad& bus_load() const noexcept { return load_; }
  bool bus_off() const noexcept { return bus_off_; }
  bool error_passive() const noexcept { return error_passive_; }
  std::uint64_t unknown_frames() const noexcept { return unknown_frames_; }
  CanPort& port() noexcept { return *port_; }
  const CanOpenBusParams& params() const noexcept { return params_; }

  /// Bus-load input of a parameter set (also used by tools to report capacity). Pure.
  static BusLoadInput load_input(const CanOpenBusParams& params);

 private:
  struct Axis {
    std::uint8_t node = 0;
    std::array<PdoMap, 4> rpdo{};
    std::array<PdoMap, 4> tpdo{};
    std::uint8_t rpdo_count = 0, tpdo_count = 0;
    std::uint8_t tpdo_all_mask = 0;
    std::uint8_t tpdo_seen_mask = 0;
    int timestamp_tpdo = -1;  ///< TPDO carrying 1013h, or −1
    bool torque_mapped = false;  ///< some TPDO carries 6077h
    cia402::AxisScaling scaling;
    RawInputs in{};
    HeartbeatConsumer heartbeat;
    ClockSyncEstimator clock;
    std::uint32_t stale_cycles = 0;
    std::uint32_t bad_in_row = 0;
    bool fault_reported = false;
    bool has_data = false;
    rt::Nanos last_rx = 0;
    CanOpenAxisDiagnostics diag;
  };
  enum class Kind : std::uint8_t { kNone, kTpdo, kEmcy, kHeartbeat };
  struct Route {
    Kind kind = Kind::kNone;
    std::uint8_t axis = 0;
    std::uint8_t pdo = 0;
  };

  void configure_node(std::size_t axis);
  void bad_frame(std::size_t axis, EventSink& events) noexcept;
  void handle(const CanFrame& f, EventSink& events) noexcept;
  void latch_bus_off(EventSink& events) noexcept;

  CanOpenBusParams params_;
  std::unique_ptr<CanPort> port_;
  std::size_t axis_count_ = 0;
  std::array<Axis, kMaxAxes> axes_{};
  std::array<Route, 2048> routes_{};
  BusLoad load_;
  HeartbeatProducer master_heartbeat_;
  rt::Nanos last_sync_ns_ = 0;
  bool sync_echo_seen_ = false;
  /// The latest SYNC times, oldest first: a late TPDO's stamp belongs to one of them.
  static constexpr std::size_t kSyncHistory = 4;
  std::array<rt::Nanos, kSyncHistory> sync_history_{};
  std::size_t sync_history_count_ = 0;
  void note_sync(rt::Nanos t) noexcept;
  bool bus_off_ = false;
  bool error_passive_ = false;
  bool degraded_this_cycle_ = false;
  bool started_ = false;
  std::uint64_t unknown_frames_ = 0;
  std::atomic<bool> ack_requested_{false};  // relaxed: a lone flag, no data published behind it
};

}  // namespace motion::drivers::canopen
