#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "drivers/cia402/scaling.hpp"
#include "drivers/ethercat/dc_lock.hpp"
#include "drivers/process_image.hpp"
#include "rt/time.hpp"

namespace motion::drivers::ethercat {

/// One axis = one CiA 402 slave, found by its position on the segment.
struct EthercatAxisParams {
  std::string name;
  std::uint16_t position = 0;      ///< auto-increment position, 0 = the slave next to the master
  std::uint32_t vendor_id = 0;     ///< expected SII vendor id; 0 accepts any
  std::uint32_t product_code = 0;  ///< expected SII product code; 0 accepts any
  OperatingMode mode = OperatingMode::kCyclicSyncPosition;
  /// The RxPDO (1600h) and TxPDO (1A00h) entries, written by SDO in PRE-OP and assigned to SM2/SM3
  /// (1C12h/1C13h). Empty: a default mapping for the mode.
  std::vector<std::pair<std::uint16_t, std::uint8_t>> rx_objects;
  std::vector<std::pair<std::uint16_t, std::uint8_t>> tx_objects;
  cia402::AxisScaling scaling;
  std::string origin;  ///< where the axis was configured ("motiond.yaml:41:7"), for errors
};

/// Everything an EtherCAT bus needs, as plain values (phase 2 maps the daemon's `backend:
/// ethercat` YAML onto this one to one).
struct EthercatBusParams {
  std::string name = "ecat0";
  std::string interface = "eth0";
  rt::Nanos period_ns = rt::kNanosPerMilli;  ///< SYNC0 cycle = the RT loop's period
  rt::Nanos sync0_shift_ns = 0;              ///< SYNC0 fires at t_k + shift
  rt::Nanos sync0_lead_ns = 20 * rt::kNanosPerMilli;  ///< first SYNC0 at least this far after activation
  std::uint32_t logical_base = 0x00010000;   ///< logical address of the process image
  rt::Nanos frame_timeout_ns = 20 * rt::kNanosPerMilli;  ///< set-up datagrams
  int frame_retries = 3;
  rt::Nanos state_timeout_ns = 3 * rt::kNanosPerSecond;  ///< each ESM transition
  rt::Nanos sdo_timeout_ns = 500 * rt::kNanosPerMilli;
  rt::Nanos watchdog_ns = 100 * rt::kNanosPerMilli;      ///< slaves' process-data watchdog (0x0420)
  std::uint32_t lost_frame_limit = 3;   ///< cycle frames lost in a row → fault
  std::uint32_t wkc_error_limit = 3;    ///< wrong working counters in a row → fault
  std::uint32_t dc_static_frames = 2000;  ///< drift-compensation frames before the cycle starts
  DcLockParams dc_lock;
  rt::Nanos dc_lock_threshold_ns = 10 * rt::kNanosPerMicro;  ///< |ε| below this for dc_lock_cycles before OP
  std::uint32_t dc_lock_cycles = 50;
  std::vector<EthercatAxisParams> axes;
};

}  // namespace motion::drivers::ethercat
