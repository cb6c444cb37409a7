#include "daemon/assembly/buses/compliant_cell_bus_factory.hpp"

#include <stdexcept>

#include "daemon/assembly/assembly.hpp"
#include "drivers/sim/compliant_cell_bus.hpp"

namespace motion::daemon {

control::CompliantScenario compliant_cell() { return control::default_scenario(); }

std::unique_ptr<drivers::Bus> make_compliant_cell_bus(const config::Config& c, const config::BusConfig& b) {
  drivers::CompliantCellBusParams p;
  p.name = b.name;
  p.period_ns = c.rt.period_us * rt::kNanosPerMicro;
  p.robot = compliant_cell().robot;
  for (std::size_t i = 0; i < b.axes.size() && i < 3; ++i) {
    p.initial_position_m[static_cast<Eigen::Index>(i)] = find_axis(c, b.axes[i]).initial_position_rad;
  }
  if (!b.environment.planes.empty()) {
    const config::ContactPlaneConfig& plane = b.environment.planes.front();
    control::ContactPlaneParams q;
    q.point_m = {plane.point_m.at(0), plane.point_m.at(1), plane.point_m.at(2)};
    q.normal = {plane.normal.at(0), plane.normal.at(1), plane.normal.at(2)};
    q.stiffness_n_m = plane.stiffness_n_m;
    q.damping_n_s_m = plane.damping_n_s_m;
    q.friction_coefficient = plane.friction_coefficient;
    q.friction_velocity_m_s = plane.friction_velocity_m_s;
    p.plane = q;
  }
  try {
    return std::make_unique<drivers::CompliantCellBus>(p);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("bus '" + b.name + "': compliant gantry: " + e.what());
  }
}

}  // namespace motion::daemon
