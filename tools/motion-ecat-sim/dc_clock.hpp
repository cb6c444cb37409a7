#pragma once

#include <cstdint>

#include "rt/time.hpp"

namespace motion::ecatsim {

/// One ESC's distributed clock: a local time that runs `drift_ppm` off the host's CLOCK_MONOTONIC,
/// the system time offset (0x0920) and delay (0x0928) the master writes, and the drift loop fed by
/// writes of the reference clock's time to 0x0910. The loop is a PI on the difference local system
/// time − (received + delay) that speeds the local clock up or down within ±kMaxCorrection: in an
/// ESC the speed counter plays that part. Allocation-free.
class DcClock {
 public:
  static constexpr double kMaxCorrection = 1000e-6;
  explicit DcClock(double drift_ppm = 0.0, rt::Nanos mono_now = 0) noexcept;

  /// Local time (ns since power-on, 64 bit) at a host instant. Non-decreasing in `mono`.
  std::uint64_t local(rt::Nanos mono) const noexcept;
  /// System time = local + offset.
  std::uint64_t system(rt::Nanos mono) const noexcept { return local(mono) + offset_; }
  /// The host instant at which the system time reaches `sys` (for SYNC0 events).
  rt::Nanos mono_at_system(std::uint64_t sys) const noexcept;

  /// A write of the reference clock's system time arriving at `mono`: one step of the drift loop.
  void on_reference(std::uint64_t received, rt::Nanos mono) noexcept;

  void set_offset(std::uint64_t offset) noexcept { offset_ = offset; }
  void set_delay(std::uint32_t delay) noexcept { delay_ = delay; }
  std::uint64_t offset() const noexcept { return offset_; }
  std::uint32_t delay() const noexcept { return delay_; }
  /// The last difference (local system time − received − delay), as 0x092C reports it.
  std::int64_t difference_ns() const noexcept { return diff_; }
  double correction() const noexcept { return corr_; }

 private:
  void set_rate(double correction, rt::Nanos mono) noexcept;
  double drift_;
  rt::Nanos mono0_;
  double local0_ = 0.0;  ///< ns, exact to well below 1 ns for days
  double corr_ = 0.0, integ_ = 0.0;
  std::uint64_t offset_ = 0;
  std::uint32_t delay_ = 0;
  std::int64_t diff_ = 0;
  rt::Nanos last_update_ = 0;
};

}  // namespace motion::ecatsim
