#include "tools/soak/fault_injector.hpp"

#include <ctime>

namespace motion::soak {

using daemon::GroupCommand;
using daemon::GroupState;

namespace {
constexpr std::uint64_t kStopTimeoutCycles = 5000;  // a stop ramp from full speed takes < 1 s
}

const char* fault_kind_name(FaultKind kind) noexcept {
  switch (kind) {
    case FaultKind::kDriveFault: return "drive_fault";
    case FaultKind::kStaleFeedback: return "stale_feedback";
    case FaultKind::kOverrun: return "overrun";
    case FaultKind::kBlockedAxis: return "blocked_axis";
    case FaultKind::kNanFeedback: return "nan_feedback";
    case FaultKind::kEncoderJump: return "encoder_jump";
    case FaultKind::kPositionLimit: return "position_limit";
    case FaultKind::kEStop: return "e_stop";
  }
  return "?";
}

rt::EventCode expected_code(FaultKind kind) noexcept {
  switch (kind) {
    case FaultKind::kDriveFault: return rt::EventCode::kDriveFault;
    case FaultKind::kStaleFeedback: return rt::EventCode::kFeedbackStale;
    case FaultKind::kOverrun: return rt::EventCode::kOverrunLimit;
    case FaultKind::kBlockedAxis: return rt::EventCode::kFollowingError;
    case FaultKind::kNanFeedback: return rt::EventCode::kNonFinite;
    case FaultKind::kEncoderJump: return rt::EventCode::kVelocityLimit;
    case FaultKind::kPositionLimit: return rt::EventCode::kPositionLimit;
    case FaultKind::kEStop: return rt::EventCode::kEStop;
  }
  return rt::EventCode::kDriveFault;
}

FaultInjector::FaultInjector(daemon::MotionCycle& cycle, drivers::SimBus& bus, rt::SimClock* clock,
                             std::uint32_t overrun_limit, std::uint64_t seed, double speed)
    : cycle_(cycle), bus_(bus), clock_(clock), overrun_limit_(overrun_limit), rng_(seed), speed_(speed) {}

void FaultInjector::command(GroupCommand::Type type) noexcept {
  GroupCommand c;
  c.type = type;
  c.group = 0;
  cycle_.commands().try_push(c);  // drained by the cycle on this same thread, so never full here
}

void FaultInjector::inject(const rt::CycleTiming& t) noexcept {
  current_ = InjectionRecord{};
  current_.id = next_id_++;
  current_.kind = static_cast<FaultKind>(rng_() % kFaultKinds);
  current_.axis = static_cast<int>(rng_() % bus_.axis_count());
  current_.injected_cycle = t.cycle;
  record_pending_ = true;
  const auto axis = static_cast<std::size_t>(current_.axis);
  switch (current_.kind) {
    case FaultKind::kDriveFault: bus_.inject_drive_fault(axis); break;
    case FaultKind::kStaleFeedback: bus_.suppress_feedback(axis, 10); break;
    case FaultKind::kOverrun:
      if (clock_ == nullptr) current_.kind = FaultKind::kEStop;  // only simulated time can be stretched
      else overruns_left_ = overrun_limit_;
      break;
    case FaultKind::kBlockedAxis: bus_.set_blocked(axis, true); break;
    case FaultKind::kNanFeedback: bus_.inject_nan_feedback(axis, 3); break;
    case FaultKind::kEncoderJump: bus_.add_encoder_offset(axis, 0.05); break;
    case FaultKind::kPositionLimit: bus_.add_encoder_offset(axis, 10.0); break;
    case FaultKind::kEStop: break;
  }
  if (current_.kind == FaultKind::kEStop) command(GroupCommand::Type::kEStop);
}

void FaultInjector::undo() noexcept {
  const auto axis = static_cast<std::size_t>(current_.axis);
  switch (current_.kind) {
    case FaultKind::kBlockedAxis: bus_.set_blocked(axis, false); break;
    case FaultKind::kEncoderJump: bus_.add_encoder_offset(axis, -0.05); break;
    case FaultKind::kPositionLimit: bus_.add_encoder_offset(axis, -10.0); break;
    default: break;
  }
}

bool FaultInjector::run_cycle(const rt::CycleTiming& t, rt::PhaseTimes& phases) noexcept {
  if (clock_ != nullptr && speed_ > 0.0 && t.cycle % 50 == 0) {
    const rt::Nanos wall = rt::monotonic_now();
    if (wall_start_ == 0) {
      wall_start_ = wall;
      sim_start_ = t.t_k;
    }
    const auto due = wall_start_ + static_cast<rt::Nanos>(static_cast<double>(t.t_k - sim_start_) / speed_);
    if (due > wall) {
      const rt::Nanos d = due - wall;
      timespec ts{static_cast<time_t>(d / rt::kNanosPerSecond), static_cast<long>(d % rt::kNanosPerSecond)};
      nanosleep(&ts, nullptr);
    }
  }
  if (phase_ == Phase::kWaitTracking && !t.shutdown_requested && t.cycle >= phase_until_) {
    if (cycle_.group(0).state() == GroupState::kEnabled) {
      inject(t);
      phase_ = Phase::kInjected;
    }
  }
  const bool keep_going = cycle_.run_cycle(t, phases);
  if (overruns_left_ > 0 && clock_ != nullptr) {
    // End this cycle half a period after the next planned wake: one overrun, no skipped cycle.
    const rt::Nanos end = t.planned_wake + t.period_ns * 3 / 2;
    if (end > clock_->now()) clock_->advance(end - clock_->now());
    --overruns_left_;
  }

  const GroupState s = cycle_.group(0).state();
  switch (phase_) {
    case Phase::kSettle:
      if (s == GroupState::kFault && t.cycle >= phase_until_) {
        // A fault nobody injected (the main thread counts it as unexpected): recover and go on.
        command(GroupCommand::Type::kFaultReset);
        phase_ = Phase::kReenable;
        phase_until_ = t.cycle + 10;
      } else if (s == GroupState::kEnabled) {
        phase_ = Phase::kWaitTracking;
        phase_until_ = t.cycle + 500 + rng_() % 3000;  // somewhere in the program: moving or dwelling
      }
      break;
    case Phase::kWaitTracking:
      break;
    case Phase::kInjected:
      if (current_.stop_cycle == 0 && (s == GroupState::kStopping || s == GroupState::kFault)) current_.stop_cycle = t.cycle;
      if (s == GroupState::kFault) {
        current_.fault_cycle = t.cycle;
        current_.stopped = true;
        undo();
        phase_ = Phase::kRecover;
        phase_until_ = t.cycle + 50;  // the drive finishes its fault reaction
      } else if (t.cycle - current_.injected_cycle > kStopTimeoutCycles || s == GroupState::kFinished ||
                 s == GroupState::kShutdown) {
        undo();
        current_.done_cycle = t.cycle;
        records_.try_push(current_);
        record_pending_ = false;
        phase_ = Phase::kSettle;
      }
      break;
    case Phase::kRecover:
      if (t.cycle >= phase_until_) {
        command(GroupCommand::Type::kFaultReset);
        phase_ = Phase::kReenable;
        phase_until_ = t.cycle + 10;
      }
      break;
    case Phase::kReenable:
      if (t.cycle >= phase_until_ && s == GroupState::kDisabled) {
        command(GroupCommand::Type::kEnable);
        if (record_pending_) {
          current_.done_cycle = t.cycle;
          records_.try_push(current_);
          record_pending_ = false;
        }
        phase_ = Phase::kSettle;
        phase_until_ = t.cycle + 2000;  // an enable that fails is a fault; give it time to show
      } else if (t.cycle >= phase_until_ + 1000) {
        command(GroupCommand::Type::kFaultReset);  // the drive was still reacting: reset again
        phase_until_ = t.cycle + 10;
      }
      break;
  }
  return keep_going;
}

}  // namespace motion::soak
