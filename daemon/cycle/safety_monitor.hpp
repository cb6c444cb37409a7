#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "control/types.hpp"
#include "daemon/cycle/group_params.hpp"
#include "drivers/process_image.hpp"
#include "rt/capacities.hpp"
#include "rt/event.hpp"

namespace motion::daemon {

/// How the group answers a fault.
enum class FaultReaction : std::uint8_t {
  kReport,     ///< a fault event only: the group is not running (or already latched)
  kGroupStop,  ///< group stop: the reference ramps down, the law tracks it, then fault
  kDriveStop,  ///< as kGroupStop, but the feedback cannot be trusted to close the loop on, so
               ///< the drives quick-stop themselves (controlword 0x0002) while the reference ramps
};

/// One fault the monitor found, as the event it becomes.
struct FaultFinding {
  rt::EventCode code = rt::EventCode::kDriveFault;
  int axis = -1;  ///< group axis, or -1 for the whole group
  double value = 0.0;
  double limit = 0.0;
  FaultReaction reaction = FaultReaction::kGroupStop;
};

/// Where the group is, as far as the monitor cares.
struct GroupSituation {
  bool active = true;       ///< not latched in fault or finished: a new fault stops the group
  bool tracking = false;    ///< enabled or stopping: the soft limits and the following error apply
  bool fault_ramp = false;  ///< stopping after a fault: already stopping, no second stop
  bool resetting = false;   ///< a fault reset is on the wire: drive faults are expected to clear
};

/// What the loop and the buses report this cycle.
struct CycleFacts {
  bool bus_fault = false;              ///< a bus of the group said kFault (it posted why)
  bool overrun_limit_reached = false;  ///< rt.overrun_limit overruns in a row
  std::uint32_t consecutive_overruns = 0;
  std::uint32_t overrun_limit = 0;
};

/// This cycle's verdict, in the order the group acts on it: the axes' faults as found, then a
/// bus stop, then the overrun limit.
struct SafetyReport {
  static constexpr std::size_t kCapacity = 5 * rt::kMaxAxes;  ///< at most five per axis
  std::array<FaultFinding, kCapacity> faults{};
  std::size_t count = 0;
  /// The law has lost an axis during a fault's stop ramp (error above twice its limit): the
  /// drives take over the stop.
  bool drives_take_over = false;
  /// A bus fault stops the group; its bus has posted the event, so the group posts none.
  bool bus_stop = false;
  bool overrun_stop = false;
  FaultFinding overrun;

  void add(const FaultFinding& f) noexcept {
    if (count < faults.size()) faults[count++] = f;
  }
};

/// The one place that decides what is a fault and how the group answers it. The buses report
/// facts (feedback, statusword, freshness, their own status); the monitor reads them with the
/// group's limits and reference, and says which faults stop the group and how. It keeps only
/// the per-axis memory a decision needs (stale-cycle counts, which drive faults were seen).
/// Value in, value out; owned by the group, RT-safe throughout.
class SafetyMonitor {
 public:
  explicit SafetyMonitor(const GroupParams& params) noexcept : params_(params) {}

  /// Checks every axis's feedback (non-finite, stale, drive fault, soft limits, following
  /// error against `reference`, overspeed of `velocity_rad_s`), then the cycle's facts. RT-safe.
  void check(const GroupSituation& where, const CycleFacts& facts,
             const std::array<const drivers::AxisFeedback*, rt::kMaxAxes>& feedback,
             const control::JointReference& reference, const control::JointVector& velocity_rad_s,
             SafetyReport& out) noexcept;

  /// Faults raised outside the checks above, defined here so that every fault's code and
  /// reaction come from one place. RT-safe.
  static FaultFinding law_output_non_finite() noexcept;
  static FaultFinding enable_timeout() noexcept;
  static FaultFinding estop() noexcept;
  /// How the group answers a fault of this code.
  static FaultReaction reaction(rt::EventCode code) noexcept;

  /// A fault reset clears what the monitor remembers. RT-safe.
  void reset() noexcept;

 private:
  static FaultFinding finding(rt::EventCode code, int axis, double value, double limit) noexcept {
    return {code, axis, value, limit, reaction(code)};
  }

  const GroupParams& params_;
  std::array<std::uint32_t, rt::kMaxAxes> stale_cycles_{};
  std::array<bool, rt::kMaxAxes> reported_{};  ///< a fresh sample was seen since construction (not cleared by reset)
  std::array<bool, rt::kMaxAxes> drive_faulted_{};
};

}  // namespace motion::daemon
