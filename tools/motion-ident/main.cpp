// motion-ident: identification of a robot's dynamic parameters, from a simulated run of the
// daemon's own cycle (simulate) or from a recording (fit), to a URDF model file.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "tools/motion-ident/commands.hpp"

namespace {

void add_common(CLI::App& app, motion::ident_tool::CommonOptions& c) {
  app.add_option("--robot", c.robot, "nominal URDF: the kinematics, and the prior for what the data cannot tell")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", c.out, "identified URDF to write")->required();
  app.add_option("--stribeck", c.stribeck_velocity_rad_s, "Stribeck velocity (rad/s): fit a Stribeck term where the data excite it");
  app.add_flag("!--no-armature", c.armature, "do not identify armatures (URDF cannot hold them)");
  app.add_option("--cutoff", c.cutoff_hz, "zero-phase low-pass on positions and torques (Hz); default 0.4 x sample rate / decimation")->check(CLI::NonNegativeNumber);
  app.add_option("--decimation", c.decimation, "every k-th filtered sample enters the fit")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--max-condition", c.max_condition, "refuse data whose regressor is worse conditioned")->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"motion-ident: dynamic parameters of a robot from a run, as a URDF"};
  app.require_subcommand(1);

  motion::ident_tool::SimulateOptions sim;
  auto* simulate = app.add_subcommand("simulate",
                                      "design an excitation, run it on a simulated TRUE arm through motiond's cycle under computed "
                                      "torque with an integral on NOMINAL carrying the payload bound, fit, write ID.urdf, validate on a second run and "
                                      "compare computed torque with the true, identified and nominal models");
  add_common(*simulate, sim.common);
  simulate->add_option("--plant", sim.plant, "the true arm (URDF, friction in <dynamics>)")->required()->check(CLI::ExistingFile);
  std::string noise = "none";
  simulate->add_option("--noise", noise, "none: exact drives; realistic: 17-bit encoders, torque noise and a 1 % bias, one cycle of bus delay")
      ->capture_default_str()
      ->check(CLI::IsMember({"none", "realistic"}));
  simulate->add_option("--record", sim.record_out, "keep the excitation's recording here (motionctl record's CSV)");
  simulate->add_option("--bounds", sim.bounds_rad, "lo,hi per joint (rad): self-collision-free ranges (default: the joint limits)")
      ->delimiter(',');
  simulate->add_option("--acceleration-limit", sim.acceleration_limit_rad_s2, "rad/s² for every joint")->capture_default_str()->check(CLI::PositiveNumber);
  simulate->add_option("--period", sim.period_s, "excitation period (s)")->capture_default_str()->check(CLI::PositiveNumber);
  simulate->add_option("--harmonics", sim.harmonics, "harmonics per joint")->capture_default_str()->check(CLI::Range(2, 10));
  simulate->add_option("--periods", sim.periods, "periods recorded")->capture_default_str()->check(CLI::Range(1, 100));
  simulate->add_option("--margin", sim.margin, "fraction of each limit the excitation uses")->capture_default_str()->check(CLI::Range(0.05, 1.0));
  simulate->add_option("--iterations", sim.iterations, "evaluations of the excitation optimiser")->capture_default_str()->check(CLI::PositiveNumber);
  simulate->add_option("--seed", sim.seed, "seed of the optimiser and of the noise")->capture_default_str();
  simulate->add_option("--tracking-wn", sim.tracking_natural_frequency_rad_s,
                       "excitation runs: the triple pole (rad/s) asked for; the feedback's delay may allow less")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  simulate->add_option("--payload-bound", sim.payload.mass_kg, "excitation runs: the most payload the arm carries (kg), in the law's model")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  simulate->add_option("--payload-radius", sim.payload.radius_m, "excitation runs: that payload as a solid sphere of this radius (m)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  simulate->add_option("--payload-offset", sim.payload.offset_m,
                       "excitation runs: that payload's centre from the last link's frame along the last joint's axis (m)")
      ->capture_default_str();
  simulate->add_option("--payload-min", sim.payload.min_mass_kg,
                       "excitation runs: the least payload the arm carries (kg; the same body); bounds the derivative loop's speed")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  simulate->add_flag("--periods-auto", sim.periods_auto,
                     "after the first run, excite again as long as its covariance says two sigma of every joint's rigid-body "
                     "torque need within the study's bound (at most 300 periods)");
  simulate->add_flag("--check", sim.check, "exit 1 unless the figures meet the study's bounds");

  motion::ident_tool::FitCommandOptions fit;
  auto* fit_cmd = app.add_subcommand("fit", "fit a recording (motionctl record's CSV) and write ID.urdf");
  add_common(*fit_cmd, fit.common);
  fit_cmd->add_option("--record", fit.record, "the recording")->required()->check(CLI::ExistingFile);
  fit_cmd->add_option("--axes", fit.axes, "the recording's axis names in the robot's joint order (default: the joint names)")
      ->delimiter(',');
  fit_cmd->add_option("--validate", fit.validate, "a second recording to validate the model on")->check(CLI::ExistingFile);

  CLI11_PARSE(app, argc, argv);
  try {
    if (simulate->parsed()) {
      sim.noise = noise == "realistic" ? motion::ident_tool::Noise::kRealistic : motion::ident_tool::Noise::kNone;
      return motion::ident_tool::run_simulate(sim);
    }
    return motion::ident_tool::run_fit(fit);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "motion-ident: %s\n", e.what());
    return 1;
  }
}
