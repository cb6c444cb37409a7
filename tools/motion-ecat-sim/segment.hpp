#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/ethercat/memory_port.hpp"
#include "tools/motion-ecat-sim/sim_slave.hpp"

namespace motion::ecatsim {

/// Faults to inject, counted in cyclic frames (frames that carry an LRW), from 1.
struct SegmentFaults {
  std::uint64_t drop_from = 0, drop_count = 0;        ///< lose these frames
  std::uint64_t wrong_wkc_from = 0, wrong_wkc_count = 0;  ///< slave 0 skips the LRW in these frames
  std::uint64_t safe_op_at = 0;                       ///< this slave falls to SAFE-OP with this AL code
  std::size_t safe_op_slave = 0;
  std::uint16_t safe_op_code = 0x001A;
  std::uint64_t drive_fault_at = 0;                   ///< drive fault with a CoE emergency
  std::size_t drive_fault_slave = 0;
  std::uint16_t drive_fault_code = 0x4310;            ///< motor over-temperature
};

struct SegmentParams {
  std::size_t slaves = 1;
  std::vector<double> drift_ppm;       ///< per slave (missing: 0)
  rt::Nanos hop_delay_ns = 1000;       ///< port to port, cable and forwarding, each way
  SlaveIdentity identity;
  std::vector<std::pair<std::size_t, SlaveIdentity>> identity_overrides;
  drivers::cia402::DrivePlantParams plant;
  SegmentFaults faults;
};

/// A line of simulated slaves. A frame passes slave 0 to N−1 and back; every slave executes every
/// datagram at its own arrival time (the frame's arrival + i hops), so auto-increment addressing,
/// broadcast ORs, working counters and the DC latch times come out as on a real line. The time a
/// frame arrives is the kernel's receive stamp (or the in-memory port's clock), so what the slaves
/// see does not depend on when this process got to run. A FrameProcessor, for the in-memory port.
class Segment final : public drivers::ethercat::FrameProcessor {
 public:
  Segment(const SegmentParams& p, rt::Nanos now);

  bool process(std::uint8_t* frame, std::size_t& len, std::size_t cap, rt::Nanos arrival_ns) noexcept override;
  /// Timers between frames (SYNC0, watchdogs).
  void tick(rt::Nanos now);

  std::size_t size() const noexcept { return slaves_.size(); }
  SimSlave& slave(std::size_t i) noexcept { return *slaves_[i]; }
  std::uint64_t cyclic_frames() const noexcept { return cyclic_; }
  std::uint64_t frames() const noexcept { return frames_; }
  std::uint64_t dropped() const noexcept { return dropped_; }
  std::uint64_t malformed() const noexcept { return malformed_; }
  SegmentFaults& faults() noexcept { return p_.faults; }
  /// Host times of every SYNC0 of slave i, once logging is on.
  void log_sync0(bool on) { log_ = on; }
  const std::vector<rt::Nanos>& sync0_log(std::size_t i) const { return sync0_log_[i]; }
  /// Writes "slave index host_ns" lines. Non-RT.
  void write_sync0_log(const std::string& path) const;

 private:
  SegmentParams p_;
  std::vector<std::unique_ptr<SimSlave>> slaves_;
  std::vector<std::vector<rt::Nanos>> sync0_log_;
  bool log_ = false;
  std::uint64_t cyclic_ = 0, frames_ = 0, dropped_ = 0, malformed_ = 0;
};

}  // namespace motion::ecatsim
