#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "daemon/motion_cycle.hpp"
#include "drivers/sim/sim_bus.hpp"
#include "rt/clock.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/event.hpp"
#include "rt/spsc_queue.hpp"

namespace motion::soak {

/// The faults of docs/faults.md rows 1–13 that the simulated bus can produce.
enum class FaultKind : std::uint8_t {
  kDriveFault,      ///< rows 1/2: the drive reports Fault
  kStaleFeedback,   ///< row 5: TPDOs lost for 10 cycles
  kOverrun,         ///< row 9: K cycles in a row run long
  kBlockedAxis,     ///< row 10: the axis hits an obstacle → following error
  kNanFeedback,     ///< row 11: the encoder reads NaN
  kEncoderJump,     ///< row 12-like soft limit: a jump that reads as overspeed
  kPositionLimit,   ///< soft position limit crossed
  kEStop,           ///< e-stop command
};
inline constexpr std::size_t kFaultKinds = 8;

const char* fault_kind_name(FaultKind kind) noexcept;
/// The fault event each kind must raise first.
rt::EventCode expected_code(FaultKind kind) noexcept;

/// One injection and how it ended, reported from the RT side to the soak's main thread.
struct InjectionRecord {
  std::uint64_t id = 0;
  FaultKind kind = FaultKind::kDriveFault;
  int axis = 0;
  std::uint64_t injected_cycle = 0;
  std::uint64_t stop_cycle = 0;     ///< first cycle the group was stopping or faulted
  std::uint64_t fault_cycle = 0;    ///< the group reached its latched fault state
  std::uint64_t done_cycle = 0;     ///< reset and re-enabled; the record is complete
  bool stopped = false;             ///< reached kFault within the timeout
};

/// Wraps the daemon's cycle task on the RT thread: waits until the group tracks a move, injects
/// one random fault, watches the group end in its stop (latched fault), undoes the cause, resets
/// and re-enables, then waits a random while before the next one. RT-safe; seeded.
class FaultInjector final : public rt::CycleTask {
 public:
  using RecordQueue = rt::SpscQueue<InjectionRecord, 256>;

  /// On simulated time, `speed` > 0 keeps it at most that many times faster than the wall
  /// clock, so the non-RT side drains the rings as it would at the real rate; 0 = flat out.
  FaultInjector(daemon::MotionCycle& cycle, drivers::SimBus& bus, rt::SimClock* clock, std::uint32_t overrun_limit,
                std::uint64_t seed, double speed);

  bool run_cycle(const rt::CycleTiming& timing, rt::PhaseTimes& phases) noexcept override;

  RecordQueue& records() noexcept { return records_; }

 private:
  enum class Phase : std::uint8_t { kSettle, kWaitTracking, kInjected, kRecover, kReenable };
  void inject(const rt::CycleTiming& t) noexcept;
  void undo() noexcept;
  void command(daemon::GroupCommand::Type type) noexcept;

  daemon::MotionCycle& cycle_;
  drivers::SimBus& bus_;
  rt::SimClock* clock_;
  std::uint32_t overrun_limit_;
  std::mt19937_64 rng_;
  double speed_;
  rt::Nanos wall_start_ = 0;
  rt::Nanos sim_start_ = 0;
  Phase phase_ = Phase::kSettle;
  std::uint64_t phase_until_ = 0;
  std::uint32_t overruns_left_ = 0;
  InjectionRecord current_;
  bool record_pending_ = false;  ///< current_ is not yet reported
  std::uint64_t next_id_ = 1;
  RecordQueue records_;
};

}  // namespace motion::soak
