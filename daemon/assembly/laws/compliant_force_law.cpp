#include "control/compliant/compliant_force_law.hpp"

#include <stdexcept>

#include "control/io/feedforward_file.hpp"
#include "daemon/assembly/buses/compliant_cell_bus_factory.hpp"
#include "daemon/assembly/compliant_checks.hpp"
#include "daemon/assembly/group_model.hpp"
#include "daemon/assembly/law_factory.hpp"
#include "daemon/assembly/plant_factory.hpp"
#include "rt/time.hpp"

namespace motion::daemon {

control::LearnedFeedforward load_group_feedforward(const config::Config& c, const config::GroupConfig& g) {
  control::FeedforwardExpectation expected;
  expected.robot = control::kCompliantGantryRobot;
  expected.axes = g.axes;
  expected.period_ns = c.rt.period_us * rt::kNanosPerMicro;
  return control::load_feedforward(resolve_robot_path(c, g.feedforward), expected);
}

void make_compliant_force_law(const config::Config& c, const config::GroupConfig& g, LawBundle& b) {
  const config::BusConfig* bus = group_bus(c, g);
  if (bus == nullptr || bus->plant != config::PlantKind::kCompliantGantry) {
    throw std::runtime_error("needs the group's axes to be exactly a compliant_gantry bus's, in order");
  }
  control::CompliantForceLawConfig cfg;
  try {
    cfg.feedforward = load_group_feedforward(c, g);
  } catch (const std::exception& e) {
    throw std::runtime_error("feedforward: " + std::string(e.what()));
  }
  cfg.end_effector_feedforward = g.compliant_force.end_effector_feedforward;
  cfg.tcp_offset_m = compliant_cell().robot.mount.tcp_m;
  cfg.object_stiffness_n_m = g.compliant_force.object_stiffness_n_m;
  cfg.impact_fraction = g.compliant_force.impact_fraction;
  cfg.period_s = rt::to_seconds(c.rt.period_us * rt::kNanosPerMicro);
  auto law = std::make_unique<control::CompliantForceLaw>(cfg);
  b.compliant = law.get();
  b.law = std::move(law);
}

}  // namespace motion::daemon
