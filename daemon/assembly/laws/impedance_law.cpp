#include "control/laws/cartesian_impedance.hpp"
#include "daemon/assembly/kinematics_factory.hpp"
#include "daemon/assembly/law_factory.hpp"
#include "rt/time.hpp"

namespace motion::daemon {
namespace {

control::WrenchSource wrench_source(config::WrenchSourceKind kind) {
  switch (kind) {
    case config::WrenchSourceKind::kSensor: return control::WrenchSource::kMeasured;
    case config::WrenchSourceKind::kNone: return control::WrenchSource::kUnmeasured;
  }
  return control::WrenchSource::kUnmeasured;
}

}  // namespace

control::ImpedanceConfig impedance_config(const config::Config& c, const config::GroupConfig& g, const LawInputs& in,
                                          Eigen::Index task_dim) {
  const config::ImpedanceConfig& s = g.impedance;
  control::ImpedanceConfig out;
  for (Eigen::Index i = 0; i < task_dim && i < control::kMaxTaskDim; ++i) {
    const config::ImpedanceAxisConfig& a = s.axes[static_cast<std::size_t>(i)];
    out.axis[static_cast<std::size_t>(i)] = {a.inertia, a.damping, a.stiffness};
  }
  out.period_s = rt::to_seconds(c.rt.period_us * rt::kNanosPerMicro);
  out.wrench_source = wrench_source(s.wrench);
  out.torque_limit_nm = in.torque_limit_nm;
  out.max_apparent_mass_kg = s.max_apparent_mass_kg;
  out.characteristic_length_m = s.characteristic_length_m;
  out.posture_frequency_rad_s = s.posture_frequency_rad_s;
  out.posture_damping_ratio = s.posture_damping_ratio;
  out.force_bandwidth_rad_s = s.force_bandwidth_rad_s;
  out.force_offset_limit_m = s.force_offset_limit_m;
  out.force_offset_rate_m_s = s.force_offset_rate_m_s;
  out.gain_ramp_s = s.gain_ramp_s;
  return out;
}

void make_impedance_law(const config::Config& c, const config::GroupConfig& g, const LawInputs& in, LawBundle& b) {
  control::DynamicsModel& model = required_model(g, config::LawKind::kImpedance, b);
  b.kinematics = task_kinematics(c, g);
  if (!b.kinematics) throw std::runtime_error(no_kinematics_reason(c, g));
  auto law = std::make_unique<control::CartesianImpedance>(*b.kinematics, model,
                                                           impedance_config(c, g, in, b.kinematics->task_dim()));
  b.impedance = law.get();
  b.law = std::move(law);
}

}  // namespace motion::daemon
