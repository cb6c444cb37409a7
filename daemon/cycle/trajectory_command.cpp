#include "daemon/cycle/trajectory_command.hpp"

#include <array>

namespace motion::daemon {

control::PlanStatus plan_trajectory(const GroupCommand& c, const control::JointVector& start,
                                    const control::JointLimits& axis_limits, control::PlannedMotion& out) noexcept {
  if (c.waypoint_count == 0 || c.waypoint_count > GroupCommand::kMaxWaypoints) return control::PlanStatus::kInvalidInput;
  std::array<control::JointVector, GroupCommand::kMaxWaypoints + 1> points;
  std::array<double, GroupCommand::kMaxWaypoints + 1> times{};
  points[0] = start;
  for (std::size_t w = 0; w < c.waypoint_count; ++w) {
    control::JointVector& p = points[w + 1];
    p = points[w];
    for (Eigen::Index i = 0; i < start.size(); ++i) {
      if ((c.axis_mask >> i) & 1u) p[i] = c.waypoint_rad[w][static_cast<std::size_t>(i)];
    }
    times[w + 1] = c.waypoint_time_s[w];
  }
  return out.plan_path(points.data(), times.data(), static_cast<int>(c.waypoint_count) + 1,
                       control::bounded(axis_limits, c.velocity_limit_rad_s, c.acceleration_limit_rad_s2,
                                        c.jerk_limit_rad_s3));
}

}  // namespace motion::daemon
