// ReferenceGenerator's excitation source: a Fourier series played in closed form after a
// quintic move to its start (GroupCommand::kExcitation).
#include "daemon/cycle/reference_generator.hpp"

#include <array>

#include "control/trajectory/limits.hpp"

namespace motion::daemon {

CommandResult ReferenceGenerator::excitation(const GroupCommand& c, rt::Nanos t_k, control::PlanStatus& status) noexcept {
  // Like a trajectory: from rest on the current reference, so not while a motion or a jog runs.
  if (source_ == MotionSource::kJog || in_motion()) return CommandResult::kBusy;
  const control::FourierSeries& s = c.excitation;
  if (!s.valid() || s.dof != params_.dof || !s.at_rest_at_start() || c.periods == 0) {
    status = control::PlanStatus::kInvalidInput;
    return CommandResult::kPlanFailed;
  }
  // The move ends at rest on q(0), where the series starts at rest: position, velocity and
  // acceleration are continuous at the join (the jerk is not: neither limit speaks of it).
  control::JointReference start;
  s.sample(0.0, start);
  std::array<double, rt::kMaxAxes> target{};
  for (Eigen::Index i = 0; i < params_.dof; ++i) {
    const AxisLimits& l = params_.limits[static_cast<std::size_t>(i)];
    // A start the move would clamp is one the series does not begin from.
    if (!(start.position[i] >= l.position_min_rad && start.position[i] <= l.position_max_rad)) {
      status = control::PlanStatus::kInvalidInput;
      return CommandResult::kPlanFailed;
    }
    target[static_cast<std::size_t>(i)] = start.position[i];
  }
  const control::JointLimits limits =
      control::bounded(axis_limits_, c.velocity_limit_rad_s, c.acceleration_limit_rad_s2, c.jerk_limit_rad_s3);
  status = plan_move(t_k, target, c.duration_s, control::MotionShape::kQuintic, limits, MotionSource::kMove);
  if (status != control::PlanStatus::kOk) return CommandResult::kPlanFailed;
  program_enabled_ = false;  // an operator's motion ends the demonstration program
  series_ = s;
  series_periods_ = c.periods;
  series_pending_ = true;
  return CommandResult::kAccepted;
}

void ReferenceGenerator::step_excitation(rt::Nanos t_k, rt::EventSink& events) noexcept {
  const double t = rt::to_seconds(t_k - series_start_);
  if (t >= series_.period_s * series_periods_) {
    finish_motion(t_k, events);  // on the move's goal, q(0), at rest: where the last period ends
    return;
  }
  series_.sample(t, reference_);
}

}  // namespace motion::daemon
