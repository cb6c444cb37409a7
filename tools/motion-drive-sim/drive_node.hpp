#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "drivers/canopen/can_port.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/canopen/pdo_mapping.hpp"
#include "drivers/canopen/sdo_server.hpp"
#include "drivers/cia402/drive_model.hpp"

namespace motion::drivesim {

/// The simulated motor + load and the drive's loops: the CiA 402 drive model both simulators share.
using PlantParams = drivers::cia402::DrivePlantParams;

/// Flags and timed faults of the command line (applied to every node of the process).
struct FaultFlags {
  double drift_ppm = 0.0;
  double offset_us = 0.0;
  bool silent = false;                 ///< never boots, never answers (docs/faults.md row 4)
  std::int64_t fault_after_ms = -1;    ///< drive fault with EMCY after this long operational
  bool fault_without_emcy = false;
  std::int64_t heartbeat_stop_after_ms = -1;
  std::int64_t suppress_tpdo_after_ms = -1;
  std::uint32_t suppress_cycles = 0;
  int pdo_length_delta = 0;            ///< every TPDO ± bytes (short/long frames)
  std::uint32_t sdo_delay_ms = 0;
  bool late_target_reached = false;
  std::int64_t bus_error_after_ms = -1;
  bool bus_off = false;                ///< with bus_error_after_ms: bus-off instead of error passive
};

/// One CiA 402 drive node: object dictionary, SDO server, NMT slave, heartbeat producer and
/// consumer, SYNC-driven PDOs, EMCY, fault injection (2000h–2007h), a plant with friction.
class DriveNode final : public drivers::canopen::ObjectAccess {
 public:
  DriveNode(std::uint8_t node_id, const PlantParams& plant, const FaultFlags& flags, std::uint32_t seed);

  /// Power-up: boot-up message, pre-operational.
  void power_up(rt::Nanos now, drivers::canopen::CanPort& port);
  void on_frame(const drivers::canopen::CanFrame& f, rt::Nanos now, drivers::canopen::CanPort& port);
  /// Internal time base: plant, heartbeat, consumer, delayed answers, timed faults.
  void tick(rt::Nanos now, drivers::canopen::CanPort& port);

  std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t>& out) override;
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& in) override;

  std::uint8_t node_id() const noexcept { return node_; }
  std::uint64_t send_failures() const noexcept { return send_failures_; }
  std::uint32_t syncs() const noexcept { return sync_count_; }

 private:
  struct Entry {
    std::uint8_t bytes = 4;
    std::int64_t value = 0;
    bool writable = true;
    std::string text;  ///< VISIBLE_STRING objects
  };
  static std::uint32_t key(std::uint16_t i, std::uint8_t s) { return (std::uint32_t{i} << 8) | s; }
  void define(std::uint16_t i, std::uint8_t s, std::uint8_t bytes, std::int64_t v, bool writable = true);
  std::int64_t get(std::uint16_t i, std::uint8_t s) const;
  void set(std::uint16_t i, std::uint8_t s, std::int64_t v);
  void reset_communication();
  std::uint32_t check_mapping(std::uint16_t map_index, std::int64_t count) const;
  void rebuild_pdos();
  void on_sync(rt::Nanos now, drivers::canopen::CanPort& port);
  drivers::cia402::DriveObjects objects() const;
  void raise_fault(std::uint16_t code, bool emcy, drivers::canopen::CanPort& port);
  void connection_lost(drivers::canopen::CanPort& port);
  void send(drivers::canopen::CanPort& port, const drivers::canopen::CanFrame& f);
  std::uint32_t local_time_us(rt::Nanos now) const;

  std::uint8_t node_;
  FaultFlags flags_;
  std::mt19937 rng_;
  std::map<std::uint32_t, Entry> od_;
  drivers::canopen::SdoServer sdo_;
  drivers::canopen::NmtState nmt_ = drivers::canopen::NmtState::kBootUp;
  drivers::cia402::DriveModel drive_;
  drivers::canopen::HeartbeatProducer heartbeat_;
  drivers::canopen::HeartbeatConsumer master_;
  std::vector<drivers::canopen::PdoMap> rpdo_, tpdo_;
  std::vector<std::uint32_t> rpdo_cob_, tpdo_cob_;
  drivers::canopen::RawOutputs rx_{};       ///< latest RPDO contents, applied at SYNC
  bool rx_pending_ = false;
  rt::Nanos operational_since_ = -1;
  rt::Nanos booted_at_ = 0;
  std::uint32_t suppress_left_ = 0;
  std::uint32_t sync_count_ = 0;
  bool heartbeat_stopped_ = false;
  bool timed_fault_done_ = false, timed_hb_done_ = false, timed_suppress_done_ = false, timed_bus_done_ = false;
  bool consumer_tripped_ = false;
  struct Delayed {
    rt::Nanos due;
    drivers::canopen::CanFrame frame;
  };
  std::deque<Delayed> delayed_;
  rt::Nanos last_now_ = 0;
  int pending_fault_ = 0;        ///< 2000h: 1 with EMCY, 2 without
  int pending_bus_error_ = 0;    ///< 2006h: 1 error passive, 2 bus-off
  int pending_garbage_ = 0;      ///< 2007h: random frames to send
  std::uint64_t send_failures_ = 0;
  std::uint8_t error_register_ = 0;
};

}  // namespace motion::drivesim
