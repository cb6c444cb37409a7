#include "daemon/assembly/robot_checks.hpp"

#include <algorithm>
#include <stdexcept>

#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/cartesian_limits.hpp"
#include "daemon/assembly/group_factory.hpp"
#include "daemon/assembly/kinematics_factory.hpp"
#include "daemon/assembly/plant_factory.hpp"
#include "daemon/cycle/cartesian_path.hpp"

namespace motion::daemon {
namespace {

constexpr double kPeakStep_s = 1e-3;

}  // namespace

std::vector<config::Finding> check_robot_files(const config::Config& c) {
  std::vector<config::Finding> found;
  for (std::size_t i = 0; i < c.buses.size(); ++i) {
    const config::BusConfig& b = c.buses[i];
    const std::string key = "buses[" + std::to_string(i) + "].robot";
    try {
      if (b.plant == config::PlantKind::kDelta3) (void)load_delta3(c, b);
      if (b.plant == config::PlantKind::kChain) (void)load_robot(c, b);
    } catch (const std::exception& e) {
      found.push_back({key, e.what()});
    }
  }
  return found;
}

std::vector<config::Finding> check_program_circle(const config::Config& c) {
  const config::ProgramConfig& p = c.program;
  if (!p.enabled || !p.circle.enabled) return {};
  const auto g = std::find_if(c.groups.begin(), c.groups.end(), [&p](const auto& group) { return group.name == p.group; });
  if (g == c.groups.end()) return {};  // the loader has said so
  try {
    std::unique_ptr<control::Kinematics> kin = group_kinematics(c, *g);
    if (!kin) return {{"program.circle", no_kinematics_reason(c, *g)}};
    const GroupParams params = group_params(c, static_cast<std::size_t>(g - c.groups.begin()));
    control::JointVector seed(kin->dof());
    for (Eigen::Index i = 0; i < kin->dof(); ++i) seed[i] = params.program.waypoints[0][static_cast<std::size_t>(i)];
    control::CartesianCurve curve = control::CartesianCurve::line(control::Vec3::Zero(), control::Vec3::Zero());
    control::ArcTimeLaw law;
    make_circle(params.program.circle, curve, law);
    control::CartesianTrajectory circle(*kin, curve, law);
    const control::PathCheck check = circle.check(seed);
    if (check.status != control::KinematicsStatus::kOk) {
      return {{"program.circle", "the circle is refused: " + control::describe(check)}};
    }
    const std::string excess = limit_excess(joint_peaks(circle, kin->dof(), kPeakStep_s), group_joint_limits(c, *g), g->axes);
    if (!excess.empty()) {
      const bool quintic = p.circle.time_law == config::CircleTimeLaw::kQuintic;
      return {{quintic ? "program.circle.duration_s" : "program.circle.speed_m_s",
               "the circle " + excess + "; allow more time for a revolution"}};
    }
  } catch (const std::exception& e) {
    return {{"program.circle", e.what()}};
  }
  return {};
}

}  // namespace motion::daemon
