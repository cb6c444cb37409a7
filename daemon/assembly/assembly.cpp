#include "daemon/assembly/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "daemon/assembly/bus_factory.hpp"
#include "daemon/assembly/group_factory.hpp"
#include "daemon/assembly/group_model.hpp"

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

std::vector<config::LawKind> prepared_laws(const config::Config& c, const config::GroupConfig& g) {
  std::vector<config::LawKind> laws = {g.law};
  const bool has_model = group_model(c, g) != nullptr;
  for (const auto& choice : config::kLawChoices) {
    const config::LawKind law = choice.value;
    if (law == g.law || config::gain_sets(g, law) != g.axes.size()) continue;
    if (law != config::LawKind::kPid && !has_model) continue;
    laws.push_back(law);
  }
  return laws;
}

std::unique_ptr<MotionCycle> build_motion_cycle(const config::Config& c, const Transports& transports) {
  std::vector<std::unique_ptr<drivers::Bus>> buses;
  for (const auto& b : c.buses) buses.push_back(make_bus(c, b, transports));
  std::vector<std::unique_ptr<AxisGroup>> groups;
  for (std::size_t gi = 0; gi < c.groups.size(); ++gi) groups.push_back(make_group(c, gi));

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
    // A bus's force/torque or compliant sensor belongs to the group that is the bus's robot.
    for (std::size_t bi = 0; bi < c.buses.size(); ++bi) {
      if (c.buses[bi].axes != g.axes) continue;
      cycle->group(gi).bind_wrench(&cycle->image(bi).wrench);
      cycle->group(gi).bind_displacement(&cycle->image(bi).displacement);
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

std::vector<std::string> group_axis_names(const config::Config& c, std::size_t group) {
  return group < c.groups.size() ? c.groups[group].axes : std::vector<std::string>{};
}

}  // namespace motion::daemon
