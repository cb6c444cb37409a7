#include "tools/motionctl/status_view.hpp"

#include <cmath>
#include <cstdio>

#include "drivers/cia402/drive_state.hpp"
#include "tools/motionctl/stats_view.hpp"

namespace motion::motionctl {

using nlohmann::json;

namespace {

const char* drive_state_name(std::uint8_t raw) {
  using drivers::cia402::DriveState;
  return raw <= static_cast<std::uint8_t>(DriveState::kFault) ? drivers::cia402::state_name(static_cast<DriveState>(raw))
                                                               : "?";
}

}  // namespace

json status_json(const dds::StateSample& s, const std::optional<dds::StatsSample>& stats) {
  const auto& c = s.cycles.back();
  json axes = json::array();
  for (std::size_t i = 0; i < s.axis_names.size() && i < c.axis_count; ++i) {
    const auto& a = c.axes[i];
    axes.push_back({{"index", i},
                    {"name", s.axis_names[i]},
                    {"position_rad", a.position_rad},
                    {"velocity_rad_s", a.velocity_rad_s},
                    {"torque_nm", a.torque_nm},
                    {"reference_rad", a.reference_rad},
                    {"following_error_rad", a.following_error_rad},
                    {"statusword", a.statusword},
                    {"drive_state", drive_state_name(a.drive_state)},
                    {"mode", a.mode}});
  }
  json j{{"group_state", dds::group_state_name(s.group_state)}, {"cycle", c.cycle}, {"t_k_ns", c.t_k}, {"axes", axes}};
  // The tool point, for a group whose robot has kinematics; null for every other group.
  j["tcp"] = c.tcp_valid ? json{{"x_m", c.tcp_m[0]},
                                {"y_m", c.tcp_m[1]},
                                {"z_m", c.tcp_m[2]},
                                {"quaternion_wxyz", {c.tcp_quaternion[0], c.tcp_quaternion[1], c.tcp_quaternion[2],
                                                     c.tcp_quaternion[3]}}}
                         : json(nullptr);
  // The impedance law's measured wrench and force targets (null where position-controlled);
  // null when another law is in use.
  if (c.impedance) {
    json targets = json::object();
    const char* names[] = {"x", "y", "z"};
    for (std::size_t k = 0; k < 3; ++k) {
      targets[names[k]] = std::isnan(c.force_target_n[k]) ? json(nullptr) : json(c.force_target_n[k]);
    }
    j["impedance"] = {{"wrench", {{"fx_n", c.wrench[0]}, {"fy_n", c.wrench[1]}, {"fz_n", c.wrench[2]},
                                  {"tx_nm", c.wrench[3]}, {"ty_nm", c.wrench[4]}, {"tz_nm", c.wrench[5]}}},
                      {"force_target_n", targets}};
  } else {
    j["impedance"] = nullptr;
  }
  if (stats) {
    j["stats"] = {{"cycles", stats->cycles},
                  {"overruns", stats->overruns},
                  {"wake_latency_p99_ns", stats->wake_latency.p99},
                  {"wake_latency_max_ns", stats->wake_latency.max},
                  {"state_queue_drops", stats->queue_drops.state},
                  {"state_write_drops", stats->state_write_drops},
                  {"commands_received", stats->commands_received},
                  {"commands_rejected", stats->commands_rejected},
                  {"law", stats->law},
                  {"version", stats->version},
                  {"config_hash", stats->config_hash}};
    j["stats"]["buses"] = json::array();
    for (const auto& b : stats->buses) {
      json bus = bus_json(b);
      // The histogram's bins are for `motionctl stats`; the status keeps the figures.
      if (bus.contains("dc_phase_error_ns")) bus["dc_phase_error_ns"].erase("counts");
      j["stats"]["buses"].push_back(std::move(bus));
    }
  }
  return j;
}

void print_status(const dds::StateSample& s, const std::optional<dds::StatsSample>& stats) {
  const auto& c = s.cycles.back();
  std::printf("group %s   cycle %llu", dds::group_state_name(s.group_state), static_cast<unsigned long long>(c.cycle));
  if (stats) {
    std::printf("   wake p99 %.1f us   overruns %llu   drops %llu", static_cast<double>(stats->wake_latency.p99) / 1e3,
                static_cast<unsigned long long>(stats->overruns),
                static_cast<unsigned long long>(stats->queue_drops.state + stats->state_write_drops));
  }
  std::printf("\n%-3s %-12s %12s %12s %10s %12s %12s  %-22s %4s\n", "#", "axis", "q (rad)", "qd (rad/s)", "tau (Nm)",
              "ref (rad)", "err (rad)", "drive", "mode");
  for (std::size_t i = 0; i < s.axis_names.size() && i < c.axis_count; ++i) {
    const auto& a = c.axes[i];
    std::printf("%-3zu %-12s %12.6f %12.6f %10.3f %12.6f %12.3e  %-22s %4d\n", i, s.axis_names[i].c_str(), a.position_rad,
                a.velocity_rad_s, a.torque_nm, a.reference_rad, a.following_error_rad, drive_state_name(a.drive_state), a.mode);
  }
  if (c.tcp_valid) {
    std::printf("tcp (m)  x %.6f  y %.6f  z %.6f   q (w x y z) %.6f %.6f %.6f %.6f\n", c.tcp_m[0], c.tcp_m[1], c.tcp_m[2],
                c.tcp_quaternion[0], c.tcp_quaternion[1], c.tcp_quaternion[2], c.tcp_quaternion[3]);
  } else {
    std::printf("tcp      none (the group's robot has no kinematics)\n");
  }
  if (c.impedance) {
    std::printf("wrench   f (N) %.3f %.3f %.3f   t (N m) %.4f %.4f %.4f\n", c.wrench[0], c.wrench[1], c.wrench[2], c.wrench[3],
                c.wrench[4], c.wrench[5]);
    std::printf("force    target (N)");
    const char* names[] = {"x", "y", "z"};
    for (std::size_t k = 0; k < 3; ++k) {
      if (std::isnan(c.force_target_n[k])) std::printf("  %s position", names[k]);
      else std::printf("  %s %.3f", names[k], c.force_target_n[k]);
    }
    std::printf("\n");
  }
  if (stats) print_bus_lines(*stats);
}

}  // namespace motion::motionctl
