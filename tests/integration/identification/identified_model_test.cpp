// The identification's output in the daemon: the URDF motion-ident wrote from a run on the
// loaded UR5 (ctest fixture ur5_identified, the noise-free study) is a group's `model:`, and
// computed torque on it tracks the loaded arm as computed torque on the truth's own file does.
// The plant here is the truth throughout: ur5_loaded.urdf with each joint's friction from its
// <dynamics>, so the law knows the machine only through what the fit wrote.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "config/loader.hpp"
#include "control/io/urdf_loader.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "tests/integration/sim_run.hpp"
#include "tests/unit/config/config_test_support.hpp"

namespace motion {
namespace {

using config::test::read_text;
using config::test::replace_once;

test::SimRun run_with_model(const std::string& model) {
  std::string yaml = read_text(MOTION_CONFIG_SOURCE_DIR "/examples/ur5_ctc.yaml");
  yaml = replace_once(yaml, "robot: ../robots/ur5.urdf", "robot: ../robots/ur5_loaded.urdf");
  yaml = replace_once(yaml, "    law: ctc\n", "    law: ctc\n    model: " + model + "\n");
  config::Config cfg = config::load_string(yaml, MOTION_CONFIG_SOURCE_DIR "/examples/t.yaml", daemon::config_checks());
  const control::ChainModel truth = control::load_urdf(MOTION_CONFIG_SOURCE_DIR "/robots/ur5_loaded.urdf");
  for (Eigen::Index i = 0; i < truth.dof(); ++i) {
    auto& f = cfg.axes[static_cast<std::size_t>(i)].friction;
    f = config::FrictionConfig{};
    f.coulomb_nm = truth.spec(i).friction.coulomb_nm;
    f.viscous_nm_s = truth.spec(i).friction.viscous_nm_s;
  }
  return test::run_on_sim_clock(cfg, 6.0);
}

TEST(IdentifiedModel, ComputedTorqueTracksTheLoadedArmAsOnTheTruth) {
  ASSERT_TRUE(std::filesystem::exists(MOTION_IDENTIFIED_URDF)) << "run by ctest after motion_ident_study_noise_free";
  const test::SimRun identified = run_with_model(MOTION_IDENTIFIED_URDF);
  const test::SimRun truth = run_with_model("../robots/ur5_loaded.urdf");
  const test::SimRun nominal = run_with_model("../robots/ur5.urdf");
  EXPECT_EQ(truth.faults, 0);
  EXPECT_EQ(identified.faults, 0);
  EXPECT_GE(nominal.faults, 1) << "the data sheet's model must lose the loaded wrist";
  // The study's bound on the tracking ratio (motion-ident --check), per axis.
  for (std::size_t i = 0; i < truth.rms_rad.size(); ++i) {
    EXPECT_LE(identified.rms_rad[i], 1.2 * truth.rms_rad[i]) << "axis " << i;
  }
}

}  // namespace
}  // namespace motion
