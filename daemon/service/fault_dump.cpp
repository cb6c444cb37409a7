#include "daemon/service/fault_dump.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <spdlog/spdlog.h>

namespace motion::daemon {

std::string resolve_state_directory(const std::string& configured) {
  if (!configured.empty()) return configured;
  if (const char* s = std::getenv("STATE_DIRECTORY"); s != nullptr && *s != '\0') {
    const std::string all(s);
    return all.substr(0, all.find(':'));
  }
  return "/var/lib/motiond";
}

FaultDumper::FaultDumper(FlightRecorder& recorder, std::string directory, std::vector<std::string> group_names,
                         std::vector<std::vector<std::string>> axis_names)
    : recorder_(recorder),
      directory_(std::move(directory)),
      group_names_(std::move(group_names)),
      axis_names_(std::move(axis_names)) {}

std::string FaultDumper::on_fault(const rt::Event& fault) {
  if (pending_.empty()) {
    pending_ = (std::filesystem::path(directory_) / ("flight-" + std::to_string(fault.sequence) + "-cycle" +
                                                     std::to_string(fault.cycle) + "-" + rt::event_name(fault.code) +
                                                     ".csv"))
                   .string();
    recorder_.request_freeze();
  }
  return pending_;
}

std::string FaultDumper::poll() {
  if (pending_.empty() || !recorder_.frozen()) return {};
  const std::string path = pending_;
  const bool ok = write_csv(path);
  recorder_.release();
  pending_.clear();
  if (!ok) {
    ++failed_;
    return {};
  }
  ++written_;
  return path;
}

std::string FaultDumper::flush_after_loop() {
  if (pending_.empty()) return {};
  recorder_.freeze_without_writer();
  return poll();
}

bool FaultDumper::write_csv(const std::string& path) {
  std::vector<std::vector<CycleSample>> groups;
  for (std::size_t g = 0; g < recorder_.groups(); ++g) groups.push_back(recorder_.snapshot(g));
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  std::ofstream out(path);
  if (!out) {
    spdlog::error("flight recorder: cannot write {} (set recorder.directory or StateDirectory=)", path);
    return false;
  }
  out << "cycle,t_k_ns,wake_latency_ns,group,state,axis,position_rad,velocity_rad_s,torque_nm,reference_rad,"
         "reference_velocity_rad_s,following_error_rad,statusword\n";
  out.precision(17);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const CycleSample& s : groups[g]) {
      for (std::size_t i = 0; i < s.axis_count; ++i) {
        const std::string& axis = g < axis_names_.size() && i < axis_names_[g].size() ? axis_names_[g][i] : "?";
        out << s.cycle << ',' << s.t_k << ',' << s.wake_latency_ns << ','
            << (g < group_names_.size() ? group_names_[g] : "?") << ',' << group_state_name(s.state) << ',' << axis
            << ',' << s.position_rad[i] << ',' << s.velocity_rad_s[i] << ',' << s.torque_nm[i] << ','
            << s.reference_rad[i] << ',' << s.reference_velocity_rad_s[i] << ',' << s.following_error_rad[i] << ','
            << s.statusword[i] << '\n';
      }
    }
  }
  out.close();
  return static_cast<bool>(out);
}

}  // namespace motion::daemon
