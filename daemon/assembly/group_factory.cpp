#include "daemon/assembly/group_factory.hpp"

#include <algorithm>
#include <stdexcept>

#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/buses/canopen_bus_factory.hpp"
#include "daemon/assembly/group_model.hpp"
#include "daemon/assembly/kinematics_factory.hpp"
#include "daemon/assembly/law_factory.hpp"
#include "daemon/assembly/plant_factory.hpp"
#include "daemon/cycle/cartesian_path.hpp"

namespace motion::daemon {

namespace {

CircleParams circle_params(const config::CircleConfig& cc) {
  CircleParams p;
  p.enabled = cc.enabled;
  for (std::size_t k = 0; k < 3; ++k) {
    p.centre_m[k] = cc.centre_m.at(k);
    p.normal[k] = cc.normal.at(k);
    p.start_direction[k] = cc.start_direction.at(k);
  }
  p.radius_m = cc.radius_m;
  p.trapezoid = cc.time_law == config::CircleTimeLaw::kTrapezoid;
  p.duration_s = cc.duration_s;
  p.speed_m_s = cc.speed_m_s;
  p.acceleration_m_s2 = cc.acceleration_m_s2;
  return p;
}

control::JointVector circle_start_joints(const config::Config& c, const config::GroupConfig& g,
                                         control::Kinematics& kinematics, const CircleParams& circle) {
  control::CartesianCurve curve = control::CartesianCurve::line(control::Vec3::Zero(), control::Vec3::Zero());
  control::ArcTimeLaw law;
  try {
    make_circle(circle, curve, law);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("program circle: " + std::string(e.what()));
  }
  control::JointVector seed(static_cast<Eigen::Index>(g.axes.size())), q = seed;
  for (std::size_t i = 0; i < g.axes.size(); ++i) seed[static_cast<Eigen::Index>(i)] = find_axis(c, g.axes[i]).initial_position_rad;
  control::TaskPose start;
  start.position_m = curve.at(0.0).position_m;
  const control::KinematicsStatus s = kinematics.inverse(start, seed, q);
  if (s != control::KinematicsStatus::kOk) {
    throw std::runtime_error("program circle: its start is refused: " + std::string(control::to_string(s)));
  }
  return q;
}

void program_circle(const config::Config& c, const config::GroupConfig& g, GroupParams& gp) {
  const std::unique_ptr<control::Kinematics> kinematics = group_kinematics(c, g);
  if (!kinematics) throw std::runtime_error("program circle: " + no_kinematics_reason(c, g));
  ProgramParams& p = gp.program;
  p.enabled = true;
  p.auto_enable = c.program.auto_enable;
  p.repeat = c.program.repeat;
  p.move_time_s = c.program.move_time_s;
  p.dwell_s = c.program.dwell_s;
  p.circle = circle_params(c.program.circle);
  const control::JointVector q = circle_start_joints(c, g, *kinematics, p.circle);
  p.waypoint_count = 1;  // the circle's start, reached by a joint move
  for (Eigen::Index i = 0; i < q.size(); ++i) p.waypoints[0][static_cast<std::size_t>(i)] = q[i];
}

}  // namespace

GroupParams group_params(const config::Config& c, std::size_t index) {
  const config::GroupConfig& g = c.groups.at(index);
  if (g.axes.empty() || g.axes.size() > rt::kMaxAxes) {
    throw std::runtime_error("group '" + g.name + "': needs 1.." + std::to_string(rt::kMaxAxes) + " axes");
  }
  GroupParams gp;
  gp.name = g.name;
  gp.index = static_cast<std::uint8_t>(index);
  gp.dof = static_cast<Eigen::Index>(g.axes.size());
  gp.period_ns = c.rt.period_us * rt::kNanosPerMicro;
  gp.velocity_filter_hz = g.velocity_filter_hz;
  for (std::size_t i = 0; i < g.axes.size(); ++i) {
    const config::AxisConfig& a = find_axis(c, g.axes[i]);
    AxisLimits& l = gp.limits[i];
    l.position_min_rad = a.position_min_rad;
    l.position_max_rad = a.position_max_rad;
    l.velocity_rad_s = a.velocity_limit_rad_s;
    l.acceleration_rad_s2 = a.acceleration_limit_rad_s2;
    l.jerk_rad_s3 = a.jerk_limit_rad_s3;
    l.torque_nm = a.torque_limit_nm;
    l.following_error_rad = a.following_error_limit_rad;
    l.following_error_velocity_gain_s = a.following_error_velocity_gain_s;
    l.velocity_fault_rad_s = a.velocity_fault_rad_s;
    for (const auto& b : c.buses) {
      if (std::find(b.axes.begin(), b.axes.end(), a.name) == b.axes.end()) continue;
      // A drive on a CANopen or EtherCAT bus runs its configured mode; a simulated drive takes the law's torque.
      if (b.backend == config::BackendKind::kCanOpen) gp.modes[i] = operating_mode(a.can.mode);
      if (b.backend == config::BackendKind::kEthercat) gp.modes[i] = operating_mode(a.ethercat.mode);
      // The compliant gantry's drives are its position-controlled servos.
      if (b.backend == config::BackendKind::kSim && b.plant == config::PlantKind::kCompliantGantry) {
        gp.modes[i] = drivers::OperatingMode::kCyclicSyncPosition;
      }
      // The group holds its axes to the same staleness rule as their bus (docs/faults.md row 5).
      gp.stale_limit_cycles = std::max(i == 0 ? 0u : gp.stale_limit_cycles, static_cast<std::uint32_t>(b.stale_after_cycles));
    }
  }
  if (c.program.enabled && c.program.group == g.name && c.program.circle.enabled) {
    program_circle(c, g, gp);
  } else if (c.program.enabled && c.program.group == g.name) {
    ProgramParams& p = gp.program;
    if (c.program.waypoints.size() > p.waypoints.size()) {
      // The loader refuses this at the line of the first waypoint too many; never cut silently.
      throw std::runtime_error("program: " + std::to_string(c.program.waypoints.size()) + " waypoints, at most " +
                               std::to_string(p.waypoints.size()));
    }
    p.enabled = true;
    p.auto_enable = c.program.auto_enable;
    p.repeat = c.program.repeat;
    p.move_time_s = c.program.move_time_s;
    p.dwell_s = c.program.dwell_s;
    p.waypoint_count = c.program.waypoints.size();
    for (std::size_t w = 0; w < p.waypoint_count; ++w) {
      for (std::size_t i = 0; i < c.program.waypoints[w].size() && i < rt::kMaxAxes; ++i) {
        p.waypoints[w][i] = c.program.waypoints[w][i];
      }
    }
  }
  return gp;
}

std::unique_ptr<AxisGroup> make_group(const config::Config& c, std::size_t index) {
  const config::GroupConfig& g = c.groups.at(index);
  const std::vector<config::LawKind> laws = prepared_laws(c, g);
  auto group = std::make_unique<AxisGroup>(group_params(c, index), make_law(c, g, laws.front(), group_model(c, g)));
  for (std::size_t k = 1; k < laws.size(); ++k) group->add_law(make_law(c, g, laws[k], group_model(c, g)));
  group->set_kinematics(group_kinematics(c, g));
  return group;
}

}  // namespace motion::daemon
