// The laws' model apart from the plant, on the UR5 example. The plant is the loaded arm
// (ur5_loaded.urdf: links 15 % heavier, a 1.5 kg payload on the last link). Computed torque's
// stiffness is M̂ ωn², so on the data sheet's model (ur5.urdf) the wrist, whose true inertia is
// many times M̂'s, is far softer than designed: the case where the law should lose, and the
// group must stop on a following error. On the plant's own file (and the plant's friction) the
// same program tracks as the example does on its own arm: RMS error below a tenth of the limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "config/loader.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "tests/integration/sim_run.hpp"
#include "tests/unit/config/config_test_support.hpp"

namespace motion {
namespace {

using config::test::read_text;
using config::test::replace_once;

test::SimRun run(const std::string& yaml) {
  return test::run_on_sim_clock(config::load_string(yaml, MOTION_EXAMPLES_DIR "/t.yaml", daemon::config_checks()), 6.0);
}

double worst_rms_to_limit(const std::string& yaml, const test::SimRun& r) {
  const config::Config cfg = config::load_string(yaml, MOTION_EXAMPLES_DIR "/t.yaml", daemon::config_checks());
  double worst = 0.0;
  for (std::size_t i = 0; i < r.rms_rad.size(); ++i) {
    worst = std::max(worst, r.rms_rad[i] / (0.1 * cfg.axes[i].following_error_limit_rad));
  }
  return worst;
}

// The example on the loaded arm. Friction feedforward stays on: without a model of its own the
// group feeds forward the axes' friction (the plant's truth); with ur5.urdf as its model, the
// friction that file states (none).
std::string loaded_arm() {
  const std::string text = read_text(MOTION_EXAMPLES_DIR "/ur5_ctc.yaml");
  return replace_once(text, "robot: ../robots/ur5.urdf", "robot: ../robots/ur5_loaded.urdf");
}

TEST(ModelMismatch, ComputedTorqueOnTheDataSheetModelLosesTheLoadedWrist) {
  const test::SimRun r = run(replace_once(loaded_arm(), "    law: ctc\n", "    law: ctc\n    model: ../robots/ur5.urdf\n"));
  EXPECT_GE(r.following_error_faults, 1);
  EXPECT_EQ(r.faults, r.following_error_faults);
  EXPECT_GE(r.first_fault_axis, 3) << "a wrist axis (3, 4, 5) stops the group";
}

TEST(ModelMismatch, ComputedTorqueOnThePlantsOwnFileTracks) {
  const test::SimRun r = run(loaded_arm());
  EXPECT_EQ(r.faults, 0);
  EXPECT_LT(worst_rms_to_limit(loaded_arm(), r), 1.0);
}

}  // namespace
}  // namespace motion
