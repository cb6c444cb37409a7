#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "config/config.hpp"

namespace motion::config {

/// FNV-1a, 64 bit (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t fnv1a_64(std::string_view bytes) noexcept;

/// Every value of `config` as `path=value` lines in a fixed order, doubles in their shortest
/// round-trip form. Comments, key order, spelling (1000 vs 1e3) and Config::source do not
/// change it; any value does. A new Config field must be added here. Not RT-safe.
std::string canonical_text(const Config& config);

/// fnv1a_64(canonical_text(config)) as 16 lower-case hex digits: a short name for "the same
/// effective configuration" to log at start and put in reports. Not RT-safe.
std::string config_hash(const Config& config);

}  // namespace motion::config
