// Every shipped example configuration loads, and runs its program on simulated time without a
// fault, tracking well inside its following-error limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "config/loader.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "rt/clock.hpp"

namespace motion {
namespace {

std::vector<std::string> example_files() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(MOTION_EXAMPLES_DIR)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class ExampleConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleConfig, LoadsAndRunsItsProgramWithoutFaults) {
  const config::Config cfg = config::load_file(GetParam());
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  rt::SimClock clock;
  rt::LoopConfig loop_cfg = daemon::loop_config(cfg, 6.0);
  rt::CycleLoop loop(clock, loop_cfg, *cycle);
  loop.run();

  rt::Event e;
  int faults = 0;
  while (cycle->events().pop(e)) {
    if (e.severity == rt::Severity::kFault) {
      ++faults;
      ADD_FAILURE() << "fault " << rt::event_name(e.code) << " at cycle " << e.cycle << " axis " << e.axis
                    << " value " << e.value << " limit " << e.limit;
    }
  }
  EXPECT_EQ(faults, 0);
  for (std::size_t g = 0; g < cycle->group_count(); ++g) {
    EXPECT_EQ(cycle->group(g).state(), daemon::GroupState::kFinished);
    const auto& axes = cfg.groups[g].axes;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const auto it = std::find_if(cfg.axes.begin(), cfg.axes.end(), [&](const auto& a) { return a.name == axes[i]; });
      ASSERT_NE(it, cfg.axes.end());
      const double rms = cycle->group(g).rms_error(i);
      if (cfg.program.enabled && cfg.program.group == cfg.groups[g].name) {
        EXPECT_GT(rms, 0.0) << axes[i];  // it moved
      }
      EXPECT_LT(rms, 0.1 * it->following_error_limit_rad) << axes[i];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleConfig, ::testing::ValuesIn(example_files()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string name = std::filesystem::path(param.param).stem().string();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace motion

namespace motion {
namespace {

// The CAN examples need a CAN interface to run; here they must at least be valid.
TEST(CanExampleConfig, IsValid) {
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(MOTION_EXAMPLES_DIR) / "can")) {
    if (entry.path().extension() != ".yaml") continue;
    const config::Config cfg = config::load_file(entry.path().string(), daemon::config_checks());
    EXPECT_EQ(cfg.buses.front().backend, config::BackendKind::kCanOpen) << entry.path();
  }
}

}  // namespace
}  // namespace motion
