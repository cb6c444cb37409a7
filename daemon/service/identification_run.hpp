#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "control/identification/excitation_design.hpp"
#include "control/models/chain_model.hpp"
#include "daemon/cycle/cycle_sample.hpp"
#include "daemon/cycle/group_command.hpp"
#include "dds/telemetry_types.hpp"
#include "rt/capacities.hpp"

namespace motion::daemon {

/// `motionctl identify` inside motiond: the excitation designed for the group's model, played on
/// the live group as the cycle's excitation command, every cycle of it recorded from the sample
/// stream the supervisor drains, then the fit and the URDF. Non-RT throughout: the design and the
/// fit run on a worker thread of this object's own, the samples arrive on the supervisor's thread,
/// and the cycle sees one ordinary excitation command (which a stop or a fault ends, as any move).
///
/// Phases (dds::IdentificationPhase): designing → exciting → fitting → done, or failed with the
/// reason from any of them; nothing is written unless done.
class IdentificationRun {
 public:
  struct Setup {
    explicit Setup(control::ChainModel model) : nominal(std::move(model)) {}
    control::ChainModel nominal;         ///< the group's model: kinematics, and the fit's prior
    ident::ExcitationLimits limits;      ///< the axes' position range, velocity and acceleration limits
    control::JointLimits move_limits;    ///< the axes' v/a/j limits, for the move to the series' start
    double cycle_period_s = 1e-3;
    /// Queues a command into the cycle (false when its ring is full). Called on the worker thread.
    std::function<bool(const GroupCommand&)> send;
  };

  explicit IdentificationRun(Setup setup);
  ~IdentificationRun();
  IdentificationRun(const IdentificationRun&) = delete;
  IdentificationRun& operator=(const IdentificationRun&) = delete;

  /// Why a new run cannot start now (one is running), else empty. Any thread.
  std::string busy() const;

  /// Starts a run for the identify command `request_id`; false when one is running. Command thread.
  bool start(std::uint64_t request_id, double duration_s, const std::string& path);

  /// Every cycle sample of the group (supervisor thread): recorded while the excitation plays; a
  /// group that leaves the enabled state ends the run as failed.
  void on_sample(const CycleSample& sample);

  /// A copy of the run's state for motiond/stats. Any thread.
  dds::IdentificationStatus status() const;
  /// Changes with every phase change (publish promptly when it does). Any thread.
  std::uint64_t changes() const;

  /// Periods and period of an excitation filling `duration_s`: whole periods of at most
  /// kLongestPeriodS, as few as that allows.
  static void fill(double duration_s, int& periods, double& period_s);
  static constexpr double kLongestPeriodS = 10.0;

 private:
  struct Row {
    std::uint64_t cycle = 0;
    bool enabled = false;
    std::array<double, rt::kMaxAxes> q{}, tau{}, ref{};  ///< ref: the fit's instruments
  };
  void work();
  bool design_and_send();
  void fit_and_write();
  void fail(const std::string& why);  // under mutex_
  void set_phase(dds::IdentificationPhase phase);  // under mutex_

  const Setup setup_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::thread worker_;
  bool quit_ = false;
  dds::IdentificationStatus status_;
  std::uint64_t changes_ = 0;
  double duration_s_ = 0.0;
  // Recording (supervisor thread, under mutex_): preallocated for the excitation's cycles.
  std::vector<Row> rows_;
  std::size_t expected_rows_ = 0;
  bool sent_ = false;       ///< the excitation command is queued
  bool started_ = false;    ///< the series has been seen playing
  std::uint64_t samples_since_send_ = 0;
  std::uint64_t wait_limit_cycles_ = 0;  ///< the move to the start must have ended by then
};

}  // namespace motion::daemon
