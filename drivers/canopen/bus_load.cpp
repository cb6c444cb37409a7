#include "drivers/canopen/bus_load.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace motion::drivers::canopen {
namespace {

double axis_bits(const AxisTraffic& a, rt::Nanos cycle_ns) noexcept {
  double bits = 0.0;
  for (const int n : a.rpdo_bytes) bits += worst_case_frame_bits(n);
  for (const int n : a.tpdo_bytes) bits += worst_case_frame_bits(n);
  if (a.heartbeat_period_ns > 0) {
    bits += worst_case_frame_bits(1) * static_cast<double>(cycle_ns) /
            static_cast<double>(a.heartbeat_period_ns);
  }
  return bits;
}

}  // namespace

BusLoad estimate_bus_load(const BusLoadInput& in, double limit) noexcept {
  BusLoad out;
  out.capacity_bits = static_cast<double>(in.bitrate_bps) * rt::to_seconds(in.cycle_ns);
  double fixed = worst_case_frame_bits(0);  // SYNC without counter
  if (in.master_heartbeat_ns > 0) {
    fixed += worst_case_frame_bits(1) * static_cast<double>(in.cycle_ns) /
             static_cast<double>(in.master_heartbeat_ns);
  }
  out.bits_per_cycle = fixed;
  for (const auto& a : in.axes) {
    const double b = axis_bits(a, in.cycle_ns);
    out.bits_per_cycle += b;
    out.per_axis_bits = std::max(out.per_axis_bits, b);
  }
  out.load = out.capacity_bits > 0.0 ? out.bits_per_cycle / out.capacity_bits : std::numeric_limits<double>::infinity();
  if (out.per_axis_bits > 0.0) {
    const double room = limit * out.capacity_bits - fixed;
    out.max_axes = room > 0.0 ? static_cast<int>(std::floor(room / out.per_axis_bits)) : 0;
  }
  return out;
}

void check_bus_load(const BusLoadInput& in, double limit) {
  const BusLoad l = estimate_bus_load(in, limit);
  if (l.load > limit) {
    std::ostringstream s;
    s << "CAN bus load " << std::round(l.load * 1000.0) / 10.0 << "% exceeds " << limit * 100.0
      << "%: " << in.axes.size() << " axes need " << std::round(l.bits_per_cycle) << " of "
      << l.capacity_bits << " bits per " << rt::to_seconds(in.cycle_ns) * 1e3 << " ms cycle at "
      << in.bitrate_bps << " bit/s (worst-case stuffing); " << l.max_axes
      << " axes with this mapping fit";
    throw std::invalid_argument(s.str());
  }
}

}  // namespace motion::drivers::canopen
