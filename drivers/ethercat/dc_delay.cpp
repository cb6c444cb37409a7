#include "drivers/ethercat/dc_delay.hpp"

namespace motion::drivers::ethercat {

std::vector<rt::Nanos> line_propagation_delays(const std::vector<DcLatch>& latches) {
  const std::size_t n = latches.size();
  std::vector<rt::Nanos> loop(n, 0), d(n, 0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    loop[i] = static_cast<rt::Nanos>(static_cast<std::uint32_t>(latches[i].port_ns[1] - latches[i].port_ns[0]));
  }
  for (std::size_t i = 0; i + 1 < n; ++i) d[i + 1] = d[i] + (loop[i] - loop[i + 1]) / 2;
  return d;
}

std::vector<std::uint64_t> system_time_offsets(const std::vector<DcLatch>& latches, const std::vector<rt::Nanos>& delays,
                                               rt::Nanos master_ns) {
  std::vector<std::uint64_t> off(latches.size(), 0);
  for (std::size_t i = 0; i < latches.size(); ++i) {
    off[i] = static_cast<std::uint64_t>(master_ns) + static_cast<std::uint64_t>(delays[i]) - latches[i].processing_unit_ns;
  }
  return off;
}

}  // namespace motion::drivers::ethercat
