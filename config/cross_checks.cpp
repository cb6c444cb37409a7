#include <algorithm>
#include <optional>
#include <unordered_map>

#include "config/schema.hpp"
#include "config/suggest.hpp"

namespace motion::config {
namespace {

std::string index_path(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

std::string at_text(Location l) {
  return "line " + std::to_string(l.line) + ", column " + std::to_string(l.column);
}

/// Names of one kind (axes, buses, groups) with where each was first defined.
class NameTable {
 public:
  /// Adds every valid `items[i].name`, reporting repeats at the repeat.
  template <class Item>
  void collect(const std::vector<Item>& items, const std::string& base, std::string_view what,
               Diagnostics& d) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string path = index_path(base, i) + ".name";
      const std::string& name = items[i].name;
      if (name.empty() || d.failed(path)) continue;
      if (const auto it = index_.find(name); it != index_.end()) {
        d.error(d.where(path), path,
                "duplicate " + std::string(what) + " name '" + name + "'; first defined at " +
                    at_text(d.where(index_path(base, it->second) + ".name")));
        continue;
      }
      index_.emplace(name, i);
      names_.push_back(name);
    }
  }

  std::optional<std::size_t> find(const std::string& name) const {
    const auto it = index_.find(name);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }
  const std::vector<std::string>& names() const noexcept { return names_; }

 private:
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<std::string> names_;
};

void check_rt(const Config& c, Diagnostics& d) {
  if (d.failed("rt.shift_us") || d.failed("rt.period_us")) return;
  if (c.rt.shift_us >= c.rt.period_us) {
    d.error(d.where("rt.shift_us"), "rt.shift_us",
            "must be less than rt.period_us (" + format_number(c.rt.period_us) + "), got " +
                format_number(c.rt.shift_us));
  }
}

/// Limits against what the drive can do: a torque limit above the drive's rating would be
/// silently clipped by the drive, and an overspeed fault below the velocity limit would trip
/// on every planned move.
void check_axis_ratings(const Config& c, Diagnostics& d) {
  for (std::size_t i = 0; i < c.axes.size(); ++i) {
    const AxisConfig& a = c.axes[i];
    const std::string base = index_path("axes", i) + ".";
    if (!d.failed(base + "torque_limit_nm") && !d.failed(base + "drive_rated_torque_nm") &&
        a.torque_limit_nm > a.drive_rated_torque_nm) {
      d.error(d.where(base + "torque_limit_nm"), base + "torque_limit_nm",
              "must not exceed drive_rated_torque_nm (" + format_number(a.drive_rated_torque_nm) +
                  "), got " + format_number(a.torque_limit_nm) +
                  "; lower the limit or fix the drive rating");
    }
    if (!d.failed(base + "velocity_limit_rad_s") && !d.failed(base + "velocity_fault_rad_s") &&
        a.velocity_fault_rad_s < a.velocity_limit_rad_s) {
      d.error(d.where(base + "velocity_fault_rad_s"), base + "velocity_fault_rad_s",
              "must be at least velocity_limit_rad_s (" + format_number(a.velocity_limit_rad_s) +
                  "), got " + format_number(a.velocity_fault_rad_s) +
                  "; every planned move would trip it");
    }
  }
}

/// motiond sends one SYNC per cycle, so a bus's SYNC period is the loop period.
void check_sync(const Config& c, Diagnostics& d) {
  if (d.failed("rt.period_us")) return;
  for (std::size_t b = 0; b < c.buses.size(); ++b) {
    const std::string path = index_path("buses", b) + ".sync_period_us";
    if (d.failed(path) || c.buses[b].sync_period_us == c.rt.period_us) continue;
    d.error(d.where(path), path,
            "must equal rt.period_us (" + format_number(c.rt.period_us) + "), got " +
                format_number(c.buses[b].sync_period_us) +
                "; motiond sends one SYNC per cycle, so change rt.period_us or drop this key");
  }
}

/// Who claimed an axis first, so a second claim can point back at it.
struct Claim {
  std::string owner;
  Location where;
};

void check_buses(const Config& c, const NameTable& axes, Diagnostics& d) {
  std::unordered_map<std::string, Claim> claimed;
  bool complete = true;  // every bus's axis list was readable
  for (std::size_t b = 0; b < c.buses.size(); ++b) {
    const BusConfig& bus = c.buses[b];
    const std::string base = index_path("buses", b) + ".axes";
    if (d.failed(base)) {
      complete = false;
      continue;
    }
    for (std::size_t k = 0; k < bus.axes.size(); ++k) {
      const std::string path = index_path(base, k);
      const std::string& name = bus.axes[k];
      if (!axes.find(name)) {
        d.error(d.where(path), path,
                "unknown axis '" + name + "'" + did_you_mean(name, axes.names()));
        continue;
      }
      const auto [it, fresh] =
          claimed.try_emplace(name, Claim{"bus '" + bus.name + "'", d.where(path)});
      if (!fresh) {
        d.error(d.where(path), path,
                "axis '" + name + "' is already on " + it->second.owner + " (" +
                    at_text(it->second.where) + "); an axis belongs to exactly one bus");
      }
    }
    const std::size_t joints = plant_joints(bus.plant);
    if (bus.backend == BackendKind::kSim && joints != 0 && bus.axes.size() != joints) {
      d.error(d.where(base), base,
              "plant '" + std::string(word_of(bus.plant)) + "' has " + std::to_string(joints) +
                  " joints, so the bus needs as many axes; got " + std::to_string(bus.axes.size()));
    }
  }
  if (!complete || c.buses.empty()) return;
  for (std::size_t i = 0; i < c.axes.size(); ++i) {
    const std::string path = index_path("axes", i) + ".name";
    const std::string& name = c.axes[i].name;
    if (name.empty() || d.failed(path) || claimed.count(name) != 0) continue;
    if (axes.find(name) != i) continue;  // a duplicate name, already reported
    d.error(d.where(path), path, "axis '" + name + "' is on no bus; list it in one bus's axes");
  }
}

void check_groups(const Config& c, const NameTable& axes, Diagnostics& d) {
  std::unordered_map<std::string, Claim> claimed;
  const double nyquist_hz = 1e6 / (2.0 * static_cast<double>(c.rt.period_us));
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    const GroupConfig& group = c.groups[g];
    const std::string base = index_path("groups", g);
    const bool axes_ok = !d.failed(base + ".axes");
    if (axes_ok) {
      for (std::size_t k = 0; k < group.axes.size(); ++k) {
        const std::string path = index_path(base + ".axes", k);
        const std::string& name = group.axes[k];
        if (!axes.find(name)) {
          d.error(d.where(path), path,
                  "unknown axis '" + name + "'" + did_you_mean(name, axes.names()));
          continue;
        }
        const auto [it, fresh] =
            claimed.try_emplace(name, Claim{"group '" + group.name + "'", d.where(path)});
        if (!fresh) {
          d.error(d.where(path), path,
                  "axis '" + name + "' is already in " + it->second.owner + " (" +
                      at_text(it->second.where) + "); an axis belongs to at most one group");
        }
      }
    }
    // The active law's gain list has one entry per axis, in group order. Every item of a
    // readable list is kept, even one with a bad value, so the count is right; an empty list was
    // missing or malformed and is reported already.
    const std::size_t gain_count = gain_sets(group, group.law);
    const std::string gains = base + "." + std::string(word_of(group.law)) + ".gains";
    if (axes_ok && !d.failed(base + ".law") && gain_count != 0 && gain_count != group.axes.size()) {
      d.error(d.where(gains), gains,
              "has " + std::to_string(gain_count) + (gain_count == 1 ? " gain set" : " gain sets") +
                  " but the group has " + std::to_string(group.axes.size()) +
                  " axes; give one per axis, in group order");
    }
    const std::string filter = base + ".velocity_filter_hz";
    if (!d.failed(filter) && !d.failed("rt.period_us") && group.velocity_filter_hz >= nyquist_hz) {
      d.error(d.where(filter), filter,
              "must be below the Nyquist frequency of rt.period_us (" + format_number(nyquist_hz) +
                  " Hz), got " + format_number(group.velocity_filter_hz));
    }
  }
}

void check_program(const Config& c, const NameTable& axes, const NameTable& groups,
                   Diagnostics& d) {
  const ProgramConfig& p = c.program;
  if (p.group.empty() || d.failed("program.group")) return;
  const auto g = groups.find(p.group);
  if (!g) {
    d.error(d.where("program.group"), "program.group",
            "unknown group '" + p.group + "'" + did_you_mean(p.group, groups.names()));
    return;
  }
  const GroupConfig& group = c.groups[*g];
  if (p.circle.enabled && !p.waypoints.empty()) {
    d.error(d.where("program.waypoints"), "program.waypoints",
            "a program traces its circle (program.circle, " + at_text(d.where("program.circle")) +
                ") or passes waypoints, not both; drop one");
    return;
  }
  if (d.failed(index_path("groups", *g) + ".axes") || d.failed("program.waypoints")) return;
  for (std::size_t w = 0; w < p.waypoints.size(); ++w) {
    const std::string path = index_path("program.waypoints", w);
    const auto& point = p.waypoints[w];
    if (point.size() != group.axes.size()) {
      d.error(d.where(path), path,
              "has " + std::to_string(point.size()) + " values but group '" + group.name +
                  "' has " + std::to_string(group.axes.size()) + " axes");
      continue;
    }
    for (std::size_t k = 0; k < point.size(); ++k) {
      const auto a = axes.find(group.axes[k]);
      if (!a) continue;
      const AxisConfig& axis = c.axes[*a];
      const std::string axis_path = index_path("axes", *a);
      if (d.failed(axis_path + ".position_min_rad") || d.failed(axis_path + ".position_max_rad")) {
        continue;
      }
      if (point[k] < axis.position_min_rad || point[k] > axis.position_max_rad) {
        const std::string value_path = index_path(path, k);
        d.error(d.where(value_path), value_path,
                "must be within the position limits of axis '" + axis.name + "' [" +
                    format_number(axis.position_min_rad) + ", " +
                    format_number(axis.position_max_rad) + "], got " + format_number(point[k]));
      }
    }
  }
}

/// The fixed capacities of the RT side (rt/capacities.hpp): more would be cut, so it is refused.
void check_capacities(const Config& config, Diagnostics& d) {
  if (config.axes.size() > kMaxAxes) {
    d.error(d.where("axes"), "axes",
            "at most " + std::to_string(kMaxAxes) + " axes are supported, got " +
                std::to_string(config.axes.size()));
  }
  const std::size_t waypoints = config.program.waypoints.size();
  if (waypoints > kMaxProgramWaypoints && !d.failed("program.waypoints")) {
    const std::string first_extra = index_path("program.waypoints", kMaxProgramWaypoints);
    d.error(d.where(first_extra), first_extra,
            "the program holds at most " + std::to_string(kMaxProgramWaypoints) + " waypoints, got " +
                std::to_string(waypoints));
  }
}

}  // namespace

void cross_check(const Config& config, Diagnostics& d) {
  check_rt(config, d);
  check_capacities(config, d);
  NameTable axes;
  NameTable buses;
  NameTable groups;
  axes.collect(config.axes, "axes", "axis", d);
  buses.collect(config.buses, "buses", "bus", d);
  groups.collect(config.groups, "groups", "group", d);
  check_axis_ratings(config, d);
  check_sync(config, d);
  check_buses(config, axes, d);
  check_groups(config, axes, d);
  check_program(config, axes, groups, d);
}

}  // namespace motion::config
