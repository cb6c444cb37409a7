#include "control/models/friction.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/bus_factory.hpp"
#include "daemon/assembly/plant_factory.hpp"
#include "drivers/sim/sim_bus.hpp"

namespace motion::daemon {

std::unique_ptr<drivers::Bus> make_sim_bus(const config::Config& c, const config::BusConfig& b) {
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
  return std::make_unique<drivers::SimBus>(p, make_plant(c, b, friction));
}

}  // namespace motion::daemon
