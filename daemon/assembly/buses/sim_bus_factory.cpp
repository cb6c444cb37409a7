#include <stdexcept>

#include "control/environment/environment.hpp"
#include "control/models/friction.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/bus_factory.hpp"
#include "daemon/assembly/buses/compliant_cell_bus_factory.hpp"
#include "daemon/assembly/buses/sim_environment.hpp"
#include "daemon/assembly/kinematics_factory.hpp"
#include "daemon/assembly/plant_factory.hpp"
#include "drivers/sim/sim_bus.hpp"

namespace motion::daemon {
namespace {

control::Vec3 vec3(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2)}; }

}  // namespace

control::Environment make_environment(const config::EnvironmentConfig& e) {
  control::Environment env;
  for (const config::ContactPlaneConfig& p : e.planes) {
    control::ContactPlaneParams params;
    params.point_m = vec3(p.point_m);
    params.normal = vec3(p.normal);
    params.stiffness_n_m = p.stiffness_n_m;
    params.damping_n_s_m = p.damping_n_s_m;
    params.friction_coefficient = p.friction_coefficient;
    params.friction_velocity_m_s = p.friction_velocity_m_s;
    env.add(params);
  }
  return env;
}

control::ForceTorqueSensorParams force_sensor_params(const config::ForceSensorConfig& s) {
  control::ForceTorqueSensorParams p;
  p.force_noise_n = vec3(s.force_noise_n);
  p.torque_noise_nm = vec3(s.torque_noise_nm);
  p.force_bias_n = vec3(s.force_bias_n);
  p.torque_bias_nm = vec3(s.torque_bias_nm);
  p.force_range_n = s.force_range_n;
  p.torque_range_nm = s.torque_range_nm;
  p.cutoff_hz = s.cutoff_hz;
  p.seed = static_cast<std::uint64_t>(s.seed);
  return p;
}

std::unique_ptr<drivers::Bus> make_sim_bus(const config::Config& c, const config::BusConfig& b) {
  if (b.plant == config::PlantKind::kCompliantGantry) return make_compliant_cell_bus(c, b);
  drivers::SimBusParams p;
  p.name = b.name;
  p.period_ns = c.rt.period_us * rt::kNanosPerMicro;
  p.substeps = b.substeps;
  p.axis_count = b.axes.size();
  control::JointFriction friction;
  for (std::size_t i = 0; i < b.axes.size(); ++i) {
    const auto& a = find_axis(c, b.axes[i]);
    auto& s = p.axes[i];
    s.name = a.name;
    s.encoder_counts_per_rev = a.encoder_counts_per_rev;
    s.rated_torque_nm = a.drive_rated_torque_nm;
    s.initial_position_rad = a.initial_position_rad;
    auto& f = friction.joint[i];
    f.coulomb_nm = a.friction.coulomb_nm;
    f.static_nm = a.friction.static_nm;
    f.stribeck_velocity_rad_s = a.friction.stribeck_velocity_rad_s;
    f.viscous_nm_s = a.friction.viscous_nm_s;
  }
  if (!b.environment.enabled) return std::make_unique<drivers::SimBus>(p, make_plant(c, b, friction));

  // The tool touches the environment: the contact plant around the bus's plant, stepped at the
  // bus's own RK4 step, and the sensor at the tool point (its frame is the tool's).
  std::unique_ptr<control::Kinematics> tool = plant_tool_kinematics(c, b);
  if (!tool) throw std::runtime_error("bus '" + b.name + "': an environment needs a robot (plant: chain or delta3)");
  const double step_s = rt::to_seconds(p.period_ns) / b.substeps;
  try {
    auto plant = std::make_unique<control::ContactPlant>(make_plant(c, b, friction), std::move(tool),
                                                         make_environment(b.environment), step_s);
    drivers::SimForceSensor sensor;
    if (b.environment.sensor.enabled) {
      sensor.sensor = std::make_unique<control::ForceTorqueSensor>(force_sensor_params(b.environment.sensor),
                                                                   rt::to_seconds(p.period_ns));
      sensor.tare_samples = static_cast<std::uint32_t>(b.environment.sensor.tare_samples);
    }
    return std::make_unique<drivers::SimBus>(p, std::move(plant), std::move(sensor));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("bus '" + b.name + "': environment: " + e.what());
  }
}

}  // namespace motion::daemon
