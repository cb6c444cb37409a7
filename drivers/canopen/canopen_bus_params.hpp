#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "drivers/cia402/scaling.hpp"
#include "drivers/process_image.hpp"
#include "rt/time.hpp"

namespace motion::drivers::canopen {

/// One PDO as the config gives it: the mapped objects in order, and where it was written
/// ("motiond.yaml:41:7") so that a refused mapping names its line.
struct CanOpenPdoParams {
  std::vector<std::pair<std::uint16_t, std::uint8_t>> objects;  ///< (index, sub-index)
  std::string origin;
};

/// One axis = one CiA 402 node.
struct CanOpenAxisParams {
  std::string name;
  std::uint8_t node_id = 1;  ///< 1–127
  OperatingMode mode = OperatingMode::kCyclicSyncTorque;
  std::vector<CanOpenPdoParams> rpdos;  ///< 1–4, RPDO1.. in order, written to 1400h/1600h..
  std::vector<CanOpenPdoParams> tpdos;  ///< 1–4, written to 1800h/1A00h..
  cia402::AxisScaling scaling;
  rt::Nanos heartbeat_producer_ns = 20 * rt::kNanosPerMilli;  ///< the drive's 1017h
  rt::Nanos heartbeat_consumer_ns = 60 * rt::kNanosPerMilli;  ///< master gives up after this
  std::int16_t abort_connection_option = 3;  ///< 6007h: 1 fault, 2 disable voltage, 3 quick stop
  std::string origin;                        ///< where the axis was configured, for errors
};

/// Everything a CANopen bus needs, as plain values (the daemon's `backend: canopen` YAML maps
/// onto this one to one).
struct CanOpenBusParams {
  std::string name = "can0";
  std::string interface = "vcan0";
  std::uint32_t bitrate_bps = 1'000'000;  ///< for the bus-load check (vcan has no bitrate)
  rt::Nanos period_ns = rt::kNanosPerMilli;  ///< SYNC period = the RT loop's period
  std::uint8_t master_node_id = 0x7F;        ///< heartbeat id of the master (0x700 + id)
  rt::Nanos master_heartbeat_ns = 10 * rt::kNanosPerMilli;  ///< master's producer period
  rt::Nanos drive_consumer_time_ns = 100 * rt::kNanosPerMilli;  ///< written into each 1016h
  rt::Nanos boot_timeout_ns = 3 * rt::kNanosPerSecond;  ///< boot-up deadline after reset comm
  rt::Nanos sdo_timeout_ns = 200 * rt::kNanosPerMilli;
  std::uint32_t stale_after_cycles = 3;   ///< cycles without all TPDOs → feedback stale
  std::uint32_t frame_error_limit = 3;    ///< malformed frames in a row per node → fault
  double bus_load_limit = 0.8;
  std::vector<CanOpenAxisParams> axes;
};

}  // namespace motion::drivers::canopen
