#pragma once

#include <cstdint>
#include <vector>

#include "drivers/ethercat/transport.hpp"

namespace motion::drivers::ethercat {

/// Reads a slave's SII EEPROM through its ESC registers: a read command with the word address
/// into 0x0502/0x0504, wait while busy, then 0x0508 holds 2 (or 4) words. Reads the fixed area,
/// then category by category up to the end marker (at most `max_words`). Throws TransportError
/// naming the station on an EEPROM error or a time-out. Non-RT.
std::vector<std::uint16_t> read_sii(Transport& t, std::uint16_t station, rt::Nanos timeout_ns,
                                    std::size_t max_words = 2048);

}  // namespace motion::drivers::ethercat
