#include "control/flexible/flexible_reference.hpp"

#include <algorithm>

namespace motion::control {

void sample_flexible_reference(const QuinticTrajectory& trajectory, double t_s, FlexibleReference& out) noexcept {
  const double T = trajectory.duration();
  const bool inside = t_s >= 0.0 && t_s < T;  // one-sided at the start: the move begins with jerk
  const double s = std::clamp(t_s / T, 0.0, 1.0);
  const double s2 = s * s;
  const double p = s2 * s * (10.0 - 15.0 * s + 6.0 * s2);
  const double p1 = 30.0 * s2 * (1.0 - 2.0 * s + s2) / T;
  const double p2 = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2) / (T * T);
  const double p3 = inside ? 60.0 * (1.0 - 6.0 * s + 6.0 * s2) / (T * T * T) : 0.0;
  const double p4 = inside ? 360.0 * (2.0 * s - 1.0) / (T * T * T * T) : 0.0;
  for (int i = 0; i < 2; ++i) {
    const double q0 = trajectory.start()[i];
    const double d = trajectory.goal()[i] - q0;
    out.q[i] = q0 + d * p;
    out.qd[i] = d * p1;
    out.qdd[i] = d * p2;
    out.q3[i] = d * p3;
    out.q4[i] = d * p4;
  }
}

}  // namespace motion::control
