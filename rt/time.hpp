#pragma once

#include <cstdint>

namespace motion::rt {

/// Nanoseconds on CLOCK_MONOTONIC (or on a simulated clock that stands in for it).
using Nanos = std::int64_t;

inline constexpr Nanos kNanosPerMicro = 1'000;
inline constexpr Nanos kNanosPerMilli = 1'000'000;
inline constexpr Nanos kNanosPerSecond = 1'000'000'000;

/// Seconds as double from nanoseconds. RT-safe.
constexpr double to_seconds(Nanos ns) noexcept { return static_cast<double>(ns) * 1e-9; }

/// Nanoseconds from seconds, rounded to nearest. RT-safe.
constexpr Nanos from_seconds(double s) noexcept {
  return static_cast<Nanos>(s * 1e9 + (s >= 0.0 ? 0.5 : -0.5));
}

}  // namespace motion::rt
