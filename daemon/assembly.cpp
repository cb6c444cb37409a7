#include "daemon/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/models/independent_axes.hpp"
#include "daemon/canopen_factory.hpp"
#include "daemon/law_factory.hpp"
#include "daemon/plant_factory.hpp"
#include "drivers/sim/sim_bus.hpp"

namespace motion::daemon {

const config::AxisConfig& find_axis(const config::Config& c, const std::string& name) {
  for (const auto& a : c.axes) {
    if (a.name == name) return a;
  }
  throw std::runtime_error("axis '" + name + "' is not defined");
}

control::JointLimits group_joint_limits(const config::Config& c, const config::GroupConfig& g) {
  const auto n = static_cast<Eigen::Index>(g.axes.size());
  control::JointLimits l;
  l.velocity.resize(n);
  l.acceleration.resize(n);
  l.jerk.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& a = find_axis(c, g.axes[static_cast<std::size_t>(i)]);
    l.velocity[i] = a.velocity_limit_rad_s;
    l.acceleration[i] = a.acceleration_limit_rad_s2;
    l.jerk[i] = a.jerk_limit_rad_s3;
  }
  return l;
}

namespace {

std::unique_ptr<drivers::Bus> make_bus(const config::Config& c, const config::BusConfig& b) {
  if (b.backend == "canopen") return make_canopen_bus(c, b);
  if (b.backend != "sim") throw std::runtime_error("bus '" + b.name + "': backend '" + b.backend + "' is not available");
  if (b.axes.size() > drivers::kMaxAxes) throw std::runtime_error("bus '" + b.name + "': too many axes");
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

/// The law's model of the machine. On a simulated bus: the plant's model family (it covers the
/// whole chain, so the group must be the bus's axes). On a CANopen bus: the robot the bus names
/// (`plant: chain`), else independent axes when every axis of the group gives its inertia.
std::unique_ptr<control::DynamicsModel> group_model(const config::Config& c, const config::GroupConfig& g) {
  for (const auto& b : c.buses) {
    if (std::find(b.axes.begin(), b.axes.end(), g.axes.front()) == b.axes.end()) continue;
    if (b.backend == "sim" || b.plant == "chain") return b.axes == g.axes ? make_model(c, b) : nullptr;
    std::vector<double> inertia;
    for (const auto& name : g.axes) {
      const auto a = std::find_if(c.axes.begin(), c.axes.end(), [&](const auto& x) { return x.name == name; });
      if (a == c.axes.end() || a->inertia_kgm2 <= 0.0) return nullptr;
      inertia.push_back(a->inertia_kgm2);
    }
    return std::make_unique<control::IndependentAxes>(inertia);
  }
  return nullptr;
}

std::size_t gain_sets(const config::GroupConfig& g, const std::string& law) {
  if (law == "pid") return g.pid.gains.size();
  if (law == "ctc") return g.ctc.gains.size();
  if (law == "robust_ctc") return g.robust_ctc.gains.size();
  return g.adaptive_ctc.gains.size();
}

}  // namespace

std::vector<std::string> prepared_laws(const config::Config& c, const config::GroupConfig& g) {
  std::vector<std::string> names = {g.law};
  const bool has_model = group_model(c, g) != nullptr;
  for (const std::string law : {"pid", "ctc", "robust_ctc", "adaptive_ctc"}) {
    if (law == g.law || gain_sets(g, law) != g.axes.size()) continue;
    if (law != "pid" && !has_model) continue;
    names.push_back(law);
  }
  return names;
}

std::unique_ptr<MotionCycle> build_motion_cycle(const config::Config& c) {
  std::vector<std::unique_ptr<drivers::Bus>> buses;
  for (const auto& b : c.buses) buses.push_back(make_bus(c, b));

  std::vector<std::unique_ptr<AxisGroup>> groups;
  for (std::size_t gi = 0; gi < c.groups.size(); ++gi) {
    const auto& g = c.groups[gi];
    if (g.axes.empty() || g.axes.size() > static_cast<std::size_t>(control::kMaxJoints)) {
      throw std::runtime_error("group '" + g.name + "': needs 1.." + std::to_string(control::kMaxJoints) + " axes");
    }
    GroupParams gp;
    gp.name = g.name;
    gp.index = static_cast<std::uint8_t>(gi);
    gp.dof = static_cast<Eigen::Index>(g.axes.size());
    gp.velocity_filter_hz = g.velocity_filter_hz;
    for (std::size_t i = 0; i < g.axes.size(); ++i) {
      const auto& a = find_axis(c, g.axes[i]);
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
      if (a.can.node_id != 0 && a.can.mode == "csp") gp.modes[i] = drivers::OperatingMode::kCyclicSyncPosition;
      if (a.can.node_id != 0 && a.can.mode == "csv") gp.modes[i] = drivers::OperatingMode::kCyclicSyncVelocity;
      // The group holds its axes to the same staleness rule as their bus (docs/faults.md row 5).
      for (const auto& b : c.buses) {
        if (std::find(b.axes.begin(), b.axes.end(), a.name) == b.axes.end()) continue;
        gp.stale_limit_cycles = std::max(i == 0 ? 0u : gp.stale_limit_cycles, static_cast<std::uint32_t>(b.stale_after_cycles));
      }
    }
    if (c.program.enabled && c.program.group == g.name) {
      ProgramParams& p = gp.program;
      p.enabled = true;
      p.auto_enable = c.program.auto_enable;
      p.repeat = c.program.repeat;
      p.move_time_s = c.program.move_time_s;
      p.dwell_s = c.program.dwell_s;
      p.waypoint_count = std::min(c.program.waypoints.size(), kMaxWaypoints);
      for (std::size_t w = 0; w < p.waypoint_count; ++w) {
        for (std::size_t i = 0; i < c.program.waypoints[w].size() && i < drivers::kMaxAxes; ++i) {
          p.waypoints[w][i] = c.program.waypoints[w][i];
        }
      }
    }
    groups.push_back(std::make_unique<AxisGroup>(gp, make_law(c, g, group_model(c, g))));
    const std::vector<std::string> laws = prepared_laws(c, g);
    for (std::size_t k = 1; k < laws.size(); ++k) {
      config::GroupConfig other = g;
      other.law = laws[k];
      groups.back()->add_law(make_law(c, other, group_model(c, g)));
    }
  }

  auto cycle = std::make_unique<MotionCycle>(std::move(buses), std::move(groups));
  for (std::size_t gi = 0; gi < c.groups.size(); ++gi) {
    const auto& g = c.groups[gi];
    for (std::size_t i = 0; i < g.axes.size(); ++i) {
      bool bound = false;
      for (std::size_t bi = 0; bi < c.buses.size() && !bound; ++bi) {
        const auto& names = c.buses[bi].axes;
        const auto it = std::find(names.begin(), names.end(), g.axes[i]);
        if (it == names.end()) continue;
        const auto slot = static_cast<std::size_t>(it - names.begin());
        auto& image = cycle->image(bi);
        cycle->group(gi).bind(i, &image.feedback[slot], &image.command[slot]);
        bound = true;
      }
      if (!bound) throw std::runtime_error("group '" + g.name + "': axis '" + g.axes[i] + "' is on no bus");
    }
  }
  return cycle;
}

rt::LoopConfig loop_config(const config::Config& c, double duration_s) {
  rt::LoopConfig l;
  l.period_ns = c.rt.period_us * rt::kNanosPerMicro;
  l.shift_ns = c.rt.shift_us * rt::kNanosPerMicro;
  l.overrun_limit = static_cast<std::uint32_t>(c.rt.overrun_limit);
  if (duration_s > 0.0) {
    l.shutdown_after_cycles = static_cast<std::uint64_t>(std::llround(duration_s * 1e9 / static_cast<double>(l.period_ns)));
  }
  l.stats_publish_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(100'000'000 / l.period_ns));  // 10 Hz
  l.full_stats_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(rt::kNanosPerSecond / l.period_ns));  // 1 Hz
  return l;
}

rt::RtSettings rt_settings(const config::Config& c) {
  rt::RtSettings s;
  s.lock_memory = c.rt.lock_memory;
  s.priority = c.rt.priority;
  s.cpu = c.rt.cpu;
  s.stack_prefault_bytes = static_cast<std::size_t>(c.rt.stack_prefault_kib) * 1024;
  return s;
}

Naming make_naming(const config::Config& config) {
  Naming n;
  for (const auto& g : config.groups) {
    n.groups.push_back(g.name);
    n.group_axes.push_back(g.axes);
  }
  for (const auto& b : config.buses) {
    n.buses.push_back(b.name);
    n.bus_axes.push_back(b.axes);
  }
  return n;
}

std::vector<std::string> group_axis_names(const config::Config& c, std::size_t group) {
  return group < c.groups.size() ? c.groups[group].axes : std::vector<std::string>{};
}

}  // namespace motion::daemon
