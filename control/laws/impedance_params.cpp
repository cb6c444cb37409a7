#include "control/laws/impedance_params.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace motion::control {

namespace {

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }
bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

[[noreturn]] void refuse(const std::string& what) { throw std::invalid_argument("impedance: " + what); }

const char* unit(Eigen::Index axis, int which) {
  static const char* linear[] = {"kg", "N s/m", "N/m"};
  static const char* angular[] = {"kg m^2", "N m s/rad", "N m/rad"};
  return axis < 3 ? linear[which] : angular[which];
}

}  // namespace

double ImpedanceAxis::natural_frequency_rad_s() const noexcept { return std::sqrt(stiffness / inertia); }

double ImpedanceAxis::damping_ratio() const noexcept { return damping / (2.0 * std::sqrt(stiffness * inertia)); }

double fastest_pole_bound_rad_s(const ImpedanceAxis& a) noexcept {
  return std::fmax(std::sqrt(a.stiffness / a.inertia), a.damping / a.inertia);
}

const char* to_string(ImpedanceCheck check) noexcept {
  switch (check) {
    case ImpedanceCheck::kOk: return "ok";
    case ImpedanceCheck::kNonFinite: return "a value is not finite";
    case ImpedanceCheck::kNonPositive: return "inertia, damping and stiffness must be > 0";
    case ImpedanceCheck::kTooFastForPeriod:
      return "the target impedance is too fast for the control period (rho*T > 0.1)";
    case ImpedanceCheck::kBadAxis: return "no such task axis";
    case ImpedanceCheck::kNoSensor: return "force targets need a measured wrench (no force/torque sensor)";
    case ImpedanceCheck::kRotationAxis: return "force targets act on translation axes (x, y, z) only";
    case ImpedanceCheck::kBeyondTorqueLimits: return "holding that force needs more torque than a joint's limit";
    case ImpedanceCheck::kForceLoopTooFast:
      return "that stiffness leaves the force loop's bandwidth above wn/5 of the axis";
  }
  return "unknown";
}

ImpedanceCheck check_axis(const ImpedanceAxis& a, double period_s) noexcept {
  if (!std::isfinite(a.inertia) || !std::isfinite(a.damping) || !std::isfinite(a.stiffness)) {
    return ImpedanceCheck::kNonFinite;
  }
  if (!(a.inertia > 0.0 && a.damping > 0.0 && a.stiffness > 0.0)) return ImpedanceCheck::kNonPositive;
  if (fastest_pole_bound_rad_s(a) * period_s > kMaxPoleTimesPeriod) return ImpedanceCheck::kTooFastForPeriod;
  return ImpedanceCheck::kOk;
}

const char* task_axis_name(Eigen::Index axis) noexcept {
  static const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  return axis >= 0 && axis < kMaxTaskDim ? names[axis] : "?";
}

void validate_impedance_config(const ImpedanceConfig& c, Eigen::Index task_dim, Eigen::Index dof) {
  if (!finite_positive(c.period_s)) refuse("period_s must be > 0");
  for (Eigen::Index i = 0; i < task_dim; ++i) {
    const ImpedanceAxis& a = c.axis[i];
    const std::string where = std::string("axis ") + task_axis_name(i) + ": ";
    switch (check_axis(a, c.period_s)) {
      case ImpedanceCheck::kOk: break;
      case ImpedanceCheck::kNonFinite: refuse(where + "inertia, damping and stiffness must be finite");
      case ImpedanceCheck::kNonPositive:
        refuse(where + "inertia, damping and stiffness must be > 0 (got " + std::to_string(a.inertia) + " " +
               unit(i, 0) + ", " + std::to_string(a.damping) + " " + unit(i, 1) + ", " + std::to_string(a.stiffness) +
               " " + unit(i, 2) + ")");
      default: {
        std::ostringstream os;
        os << where << "stiffness " << a.stiffness << ' ' << unit(i, 2) << " and damping " << a.damping << ' '
           << unit(i, 1) << " with inertia " << a.inertia << ' ' << unit(i, 0) << " at period " << c.period_s
           << " s give rho*T = " << fastest_pole_bound_rad_s(a) * c.period_s << " > " << kMaxPoleTimesPeriod
           << " (rho = max(sqrt(K/M), B/M)): the sampled loop would not be the target";
        refuse(os.str());
      }
    }
  }
  if (c.torque_limit_nm.size() != dof) {
    refuse("torque_limit_nm has " + std::to_string(c.torque_limit_nm.size()) + " entries for " + std::to_string(dof) +
           " joints");
  }
  for (Eigen::Index i = 0; i < dof; ++i) {
    if (!finite_positive(c.torque_limit_nm[i])) refuse("torque_limit_nm of joint " + std::to_string(i) + " must be > 0");
  }
  if (std::isnan(c.max_apparent_mass_kg) || !(c.max_apparent_mass_kg > 0.0)) {
    refuse("max_apparent_mass_kg must be > 0 (+inf turns singularity damping off)");
  }
  if (!finite_positive(c.characteristic_length_m)) refuse("characteristic_length_m must be > 0");
  if (!finite_non_negative(c.posture_frequency_rad_s)) refuse("posture_frequency_rad_s must be >= 0");
  if (!finite_non_negative(c.posture_damping_ratio)) refuse("posture_damping_ratio must be >= 0");
  if (c.posture_frequency_rad_s * c.period_s > kMaxPoleTimesPeriod) {
    refuse("posture_frequency_rad_s " + std::to_string(c.posture_frequency_rad_s) + " is too fast for the period");
  }
  if (!finite_positive(c.force_bandwidth_rad_s)) refuse("force_bandwidth_rad_s must be > 0");
  for (Eigen::Index i = 0; i < std::min<Eigen::Index>(task_dim, 3); ++i) {
    const double wn = c.axis[i].natural_frequency_rad_s();
    if (c.force_bandwidth_rad_s > wn / 5.0) {
      refuse("force_bandwidth_rad_s " + std::to_string(c.force_bandwidth_rad_s) + " must be <= wn/5 = " +
             std::to_string(wn / 5.0) + " rad/s of axis " + task_axis_name(i) +
             " (the force loop must be slower than the impedance it acts through)");
    }
  }
  if (!finite_positive(c.force_offset_limit_m)) refuse("force_offset_limit_m must be > 0");
  if (!finite_positive(c.force_offset_rate_m_s)) refuse("force_offset_rate_m_s must be > 0");
  if (!(std::isfinite(c.gain_ramp_s) && c.gain_ramp_s >= c.period_s)) {
    refuse("gain_ramp_s must be at least one period (" + std::to_string(c.period_s) + " s)");
  }
}

}  // namespace motion::control
