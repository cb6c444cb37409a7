#include "daemon/assembly/impedance_checks.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "config/yaml_reader.hpp"
#include "control/environment/force_torque_sensor.hpp"
#include "control/laws/impedance_params.hpp"
#include "daemon/assembly/buses/sim_environment.hpp"
#include "daemon/assembly/group_factory.hpp"
#include "daemon/assembly/group_model.hpp"
#include "daemon/assembly/kinematics_factory.hpp"
#include "daemon/assembly/law_factory.hpp"
#include "rt/time.hpp"

namespace motion::daemon {
namespace {

bool uses_impedance(const config::GroupConfig& g) {
  return g.law == config::LawKind::kImpedance || g.impedance.enabled;
}

/// The simulated bus whose axes are the group's: where its sensor would be.
const config::BusConfig* group_bus(const config::Config& c, const config::GroupConfig& g) {
  const auto it = std::find_if(c.buses.begin(), c.buses.end(), [&g](const config::BusConfig& b) { return b.axes == g.axes; });
  return it == c.buses.end() ? nullptr : &*it;
}

/// The key of the config field a message of validate_impedance_config names, else the section.
std::string key_named_in(const std::string& section, const std::string& message) {
  for (const char* field : {"posture_frequency_rad_s", "posture_damping_ratio", "max_apparent_mass_kg",
                            "characteristic_length_m", "force_bandwidth_rad_s", "force_offset_limit_m",
                            "force_offset_rate_m_s", "gain_ramp_s"}) {
    if (message.find(field) != std::string::npos) return section + "." + field;
  }
  return section;
}

void check_axes(const config::ImpedanceConfig& s, Eigen::Index task_dim, double period_s, const std::string& section,
                std::vector<config::Finding>& found) {
  for (std::size_t i = 0; i < config::kTaskAxisNames.size(); ++i) {
    const std::string key = section + "." + std::string(config::kTaskAxisNames[i]);
    const config::ImpedanceAxisConfig& a = s.axes[i];
    const bool in_task = static_cast<Eigen::Index>(i) < task_dim;
    if (in_task && !a.given) {
      found.push_back({section, "axis " + std::string(config::kTaskAxisNames[i]) +
                                    " is missing: the robot's task has " + std::to_string(task_dim) +
                                    " axes and each needs inertia, damping and stiffness"});
      continue;
    }
    if (!in_task && a.given) {
      found.push_back({key, "the robot's task has " + std::to_string(task_dim) +
                                " axes (x, y, z: its tool does not turn); no rotation axis to set"});
      continue;
    }
    if (!in_task) continue;
    const control::ImpedanceAxis axis{a.inertia, a.damping, a.stiffness};
    if (control::check_axis(axis, period_s) != control::ImpedanceCheck::kTooFastForPeriod) continue;
    const double spring = std::sqrt(a.stiffness / a.inertia), damper = a.damping / a.inertia;
    found.push_back({key + (damper > spring ? ".damping" : ".stiffness"),
                     "rho*T = " + config::format_number(control::fastest_pole_bound_rad_s(axis) * period_s) + " > " +
                         config::format_number(control::kMaxPoleTimesPeriod) +
                         " at period " + config::format_number(period_s) +
                         " s (rho = max(sqrt(K/M), B/M) = max(" + config::format_number(spring) + ", " +
                         config::format_number(damper) + ") rad/s): the sampled loop would not be the target; "
                         "lower it or raise inertia"});
  }
}

std::vector<config::Finding> check_group(const config::Config& c, const config::GroupConfig& g, std::size_t index) {
  const std::string section = "groups[" + std::to_string(index) + "].impedance";
  const std::unique_ptr<control::Kinematics> kin = task_kinematics(c, g);
  if (!kin) return {{section, no_kinematics_reason(c, g)}};
  if (!group_model(c, g)) return {{section, "the impedance law needs a model: the group's axes must be its bus's"}};
  const config::ImpedanceConfig& s = g.impedance;
  std::vector<config::Finding> found;
  const control::ImpedanceConfig law = impedance_config(c, g, law_inputs(c, g), kin->task_dim());
  check_axes(s, kin->task_dim(), law.period_s, section, found);
  if (!found.empty()) return found;
  try {
    control::validate_impedance_config(law, kin->task_dim(), kin->dof());
  } catch (const std::invalid_argument& e) {
    found.push_back({key_named_in(section, e.what()), e.what()});
  }
  const config::BusConfig* bus = group_bus(c, g);
  const bool sensed = bus != nullptr && bus->environment.sensor.enabled;
  if (s.wrench == config::WrenchSourceKind::kSensor && !sensed) {
    found.push_back({section + ".wrench", "wrench: sensor needs a force/torque sensor on the group's bus "
                                          "(its environment.sensor); write wrench: none to run without one"});
  }
  return found;
}

}  // namespace

std::vector<config::Finding> check_impedance(const config::Config& c) {
  std::vector<config::Finding> found;
  for (std::size_t i = 0; i < c.groups.size(); ++i) {
    const config::GroupConfig& g = c.groups[i];
    if (!uses_impedance(g)) continue;
    try {
      for (config::Finding& f : check_group(c, g, i)) found.push_back(std::move(f));
    } catch (const std::exception& e) {
      found.push_back({"groups[" + std::to_string(i) + "].impedance", e.what()});
    }
  }
  return found;
}

std::vector<config::Finding> check_environments(const config::Config& c) {
  std::vector<config::Finding> found;
  const double period_s = rt::to_seconds(c.rt.period_us * rt::kNanosPerMicro);
  for (std::size_t i = 0; i < c.buses.size(); ++i) {
    const config::BusConfig& b = c.buses[i];
    if (!b.environment.enabled) continue;
    const std::string section = "buses[" + std::to_string(i) + "].environment";
    if (b.plant == config::PlantKind::kCompliantGantry && b.backend == config::BackendKind::kSim) continue;  // compliant_checks
    if (b.backend != config::BackendKind::kSim || !config::plant_has_robot(b.plant)) {
      found.push_back({section, "an environment belongs to a simulated bus with a robot (backend: sim, plant: chain "
                                "or delta3): it acts on the robot's tool point"});
      continue;
    }
    const auto& planes = b.environment.planes;
    if (planes.size() > control::kMaxContactPlanes) {
      found.push_back({section + ".planes[" + std::to_string(control::kMaxContactPlanes) + "]",
                       "at most " + std::to_string(control::kMaxContactPlanes) + " planes"});
      continue;
    }
    for (std::size_t j = 0; j < planes.size(); ++j) {
      try {
        config::EnvironmentConfig one;
        one.planes = {planes[j]};
        (void)make_environment(one);
      } catch (const std::invalid_argument& e) {
        const std::string key = section + ".planes[" + std::to_string(j) + "]";
        found.push_back({std::string(e.what()).find("normal") != std::string::npos ? key + ".normal" : key, e.what()});
      }
    }
    if (!b.environment.sensor.enabled) continue;
    try {
      (void)control::ForceTorqueSensor(force_sensor_params(b.environment.sensor), period_s);
    } catch (const std::invalid_argument& e) {
      const bool cutoff = std::string(e.what()).find("cutoff") != std::string::npos;
      found.push_back({section + (cutoff ? ".sensor.cutoff_hz" : ".sensor"), e.what()});
    }
  }
  return found;
}

}  // namespace motion::daemon
