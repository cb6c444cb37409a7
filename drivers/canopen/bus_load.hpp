#pragma once

#include <cstdint>
#include <vector>

#include "rt/time.hpp"

namespace motion::drivers::canopen {

/// Worst-case length in bits of a classic CAN frame with an 11-bit identifier and `data_bytes`
/// bytes, bit stuffing included, interframe space included:
///   8n + 47 fixed bits, plus one stuff bit per 4 bits of the 34 + 8n stuffable bits
///   (SOF to CRC) after the first: floor((34 + 8n − 1) / 4).
/// (Davis, Burns, Bril, Lukkien: "CAN schedulability analysis: refuted, revisited and revised".)
constexpr int worst_case_frame_bits(int data_bytes) noexcept {
  return 8 * data_bytes + 47 + (34 + 8 * data_bytes - 1) / 4;
}

/// Traffic of one axis (one node): its PDO lengths and heartbeat period.
struct AxisTraffic {
  std::vector<int> rpdo_bytes;  ///< every cycle
  std::vector<int> tpdo_bytes;  ///< every cycle
  rt::Nanos heartbeat_period_ns = 0;  ///< the node's 1017h (0 = none)
};

struct BusLoadInput {
  std::uint32_t bitrate_bps = 1'000'000;
  rt::Nanos cycle_ns = rt::kNanosPerMilli;  ///< SYNC period
  rt::Nanos master_heartbeat_ns = 0;        ///< the master's producer period (0 = none)
  std::vector<AxisTraffic> axes;
};

struct BusLoad {
  double bits_per_cycle = 0.0;   ///< SYNC + PDOs + heartbeats averaged over the cycle
  double capacity_bits = 0.0;    ///< bitrate · cycle
  double load = 0.0;             ///< bits_per_cycle / capacity (1.0 = saturated)
  double per_axis_bits = 0.0;    ///< of the heaviest axis
  int max_axes = 0;              ///< axes like the heaviest that fit under `limit`
};

/// The estimate for a configuration. `limit` is the refusal threshold (0.8). Pure.
BusLoad estimate_bus_load(const BusLoadInput& in, double limit = 0.8) noexcept;

/// Throws std::invalid_argument when the load exceeds `limit`, saying how many axes fit. Non-RT.
void check_bus_load(const BusLoadInput& in, double limit = 0.8);

}  // namespace motion::drivers::canopen
