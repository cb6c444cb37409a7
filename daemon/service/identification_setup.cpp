#include "daemon/service/identification_setup.hpp"

#include <unistd.h>

#include <filesystem>
#include <optional>

#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/group_model.hpp"
#include "daemon/assembly/plant_factory.hpp"

namespace motion::daemon {

std::unique_ptr<IdentificationRun> make_identification(const config::Config& config, const config::GroupConfig& group,
                                                       std::function<bool(const GroupCommand&)> send, std::string& why_not) {
  const std::string file = model_file(config, group);
  const std::string refused = "identify refused: group '" + group.name + "' ";
  if (file.empty()) {
    why_not = refused + "has no robot model file (give the group a `model:` or its bus a `robot:`)";
    return nullptr;
  }
  const config::BusConfig* bus = group_bus(config, group);
  if (bus != nullptr && bus->plant == config::PlantKind::kDelta3) {
    why_not = refused + "is a delta-3: identification takes a serial chain";
    return nullptr;
  }
  std::optional<control::ChainModel> model;
  try {
    model.emplace(load_chain_file(config, file, "group '" + group.name + "': model"));
  } catch (const std::exception& e) {
    why_not = refused + "has no serial-chain model to identify: " + e.what();
    return nullptr;
  }
  IdentificationRun::Setup s(std::move(*model));
  if (static_cast<std::size_t>(s.nominal.dof()) != group.axes.size()) {
    why_not = refused + "has " + std::to_string(group.axes.size()) + " axes, its model " + std::to_string(s.nominal.dof()) + " joints";
    return nullptr;
  }
  const auto n = static_cast<Eigen::Index>(group.axes.size());
  s.limits.position_min_rad.resize(n);
  s.limits.position_max_rad.resize(n);
  s.limits.velocity_rad_s.resize(n);
  s.limits.acceleration_rad_s2.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const config::AxisConfig& a = find_axis(config, group.axes[static_cast<std::size_t>(i)]);
    s.limits.position_min_rad[i] = a.position_min_rad;
    s.limits.position_max_rad[i] = a.position_max_rad;
    s.limits.velocity_rad_s[i] = a.velocity_limit_rad_s;
    s.limits.acceleration_rad_s2[i] = a.acceleration_limit_rad_s2;
  }
  s.move_limits = group_joint_limits(config, group);
  s.cycle_period_s = static_cast<double>(config.rt.period_us) * 1e-6;
  s.send = std::move(send);
  return std::make_unique<IdentificationRun>(std::move(s));
}

std::string output_path_refusal(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path dir = p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "identify refused: directory " + dir.string() + " does not exist";
  if (::access(dir.c_str(), W_OK) != 0) return "identify refused: motiond may not write in " + dir.string();
  if (fs::is_directory(p, ec)) return "identify refused: " + path + " is a directory";
  if (fs::exists(p, ec) && ::access(p.c_str(), W_OK) != 0) return "identify refused: motiond may not overwrite " + path;
  return {};
}

}  // namespace motion::daemon
