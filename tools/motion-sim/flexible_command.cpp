#include "tools/motion-sim/flexible_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "control/flexible/flexible_gains.hpp"
#include "control/flexible/flexible_scenario.hpp"

namespace {

using motion::control::LawKind;
using motion::control::ScenarioConfig;
using motion::control::ScenarioResult;

struct FlexibleOptions {
  std::vector<double> stiffness{200.0, 1000.0, 10000.0};
  std::string format = "tsv";
  std::string plot_dir;
  bool measured = false;
  std::string rigid_feedback = "link";
  std::uint64_t seed = 1;
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4e", v);
  return buf;
}

void write_plot(const std::filesystem::path& dir, const ScenarioResult& r, bool measured) {
  std::filesystem::create_directories(dir);
  const std::string stem = std::string("flexible_") + motion::control::law_name(r.law) + "_k" +
                           std::to_string(static_cast<long>(r.stiffness)) + (measured ? "_measured" : "");
  const std::filesystem::path data = dir / (stem + ".dat");
  {
    std::ofstream out(data);
    out << "# t q1_ref q1 q2_ref q2 tau1 tau2\n";
    for (const auto& s : r.trace) {
      out << s.t_s << ' ' << s.q_ref[0] << ' ' << s.q[0] << ' ' << s.q_ref[1] << ' ' << s.q[1] << ' ' << s.tau[0]
          << ' ' << s.tau[1] << '\n';
    }
  }
  const std::filesystem::path script = dir / (stem + ".gp");
  {
    std::ofstream gp(script);
    gp << "set terminal pngcairo size 1000,700 noenhanced\n"
       << "set output '" << (dir / (stem + ".png")).string() << "'\n"
       << "set multiplot layout 2,1 title '" << motion::control::law_name(r.law) << ", K = " << r.stiffness
       << " N m/rad" << (measured ? " (measured)" : "") << (r.diverged ? " - diverged" : "") << "'\n"
       << "set grid\nset xlabel 't (s)'\nset ylabel 'q (rad)'\nset yrange [-4:7.5]\n"
       << "plot '" << data.string() << "' u 1:2 w l lw 2 t 'q1 reference', '' u 1:3 w l t 'q1 link', "
       << "'' u 1:4 w l lw 2 t 'q2 reference', '' u 1:5 w l t 'q2 link'\n"
       << "set autoscale y\nset yrange [-210:210]\nset ylabel 'torque (N m)'\n"
       << "plot '" << data.string() << "' u 1:6 w l t 'tau1', '' u 1:7 w l t 'tau2'\n"
       << "unset multiplot\n";
  }
  const std::string cmd = "gnuplot '" + script.string() + "'";
  if (std::system(cmd.c_str()) != 0) {
    throw std::runtime_error("gnuplot failed on " + script.string());
  }
}

int run(const FlexibleOptions& opt) {
  if (opt.format != "tsv" && opt.format != "md") throw CLI::ValidationError("--format", "tsv or md");
  ScenarioConfig base;
  base.measured = opt.measured;
  base.sensors.seed = opt.seed;
  base.record = !opt.plot_dir.empty();
  base.rigid_ctc_on_motor = opt.rigid_feedback == "motor";
  const double control_hz = 1.0 / base.control_period_s;
  const double plant_hz = 1.0 / base.plant_substep_s;

  std::ostringstream header;
  header << "# motion-sim flexible: elastic-joint 2-link arm (study §2.3), quintic (0, 0) -> (2pi, -pi) rad in "
         << base.duration_s << " s, starting at rest on it\n"
         << "# plant: reduced model eq. (3), RK4 at " << plant_hz << " Hz; control: " << control_hz
         << " Hz, zero-order hold\n"
         << "# motor torque saturated at +/-" << base.torque_limit_nm << " N m on both joints; diverged = |q - q_d| > "
         << base.divergence_bound_rad << " rad or non-finite\n"
         << "# max_demand_nm: the largest |tau| a law asked for, before the limit; saturated: fraction of cycles clipped\n"
         << "# mse: mean squared link error (rad^2) over every control cycle of 0-" << base.duration_s << " s\n"
         << "# rigid_ctc feeds back the " << (base.rigid_ctc_on_motor ? "motor encoder" : "link") << "\n";
  if (opt.measured) {
    const auto& s = base.sensors;
    header << "# measured: encoders motor " << s.motor_counts_per_rev << " / link " << s.link_counts_per_rev
           << " counts/rev, noise sigma " << s.encoder_noise_counts << " count; torque sensor " << s.torque_resolution_nm
           << " N m LSB, noise sigma " << s.torque_noise_nm << " N m; seed " << s.seed
           << "; model-based observer, poles at " << base.observer_bandwidth_rad_s << " rad/s\n";
  } else {
    header << "# ideal: every law reads the true state\n";
  }
  std::cout << header.str();

  const bool md = opt.format == "md";
  if (md) {
    std::cout << "\n| law | stiffness | mse_j1 | mse_j2 | max_demand_nm | saturated | diverged |" << (opt.measured ? " sensors |" : "")
              << "\n|---|---|---|---|---|---|---|" << (opt.measured ? "---|" : "") << '\n';
  } else {
    std::cout << "law\tstiffness\tmse_j1\tmse_j2\tmax_demand_nm\tsaturated\tdiverged" << (opt.measured ? "\tsensors" : "") << '\n';
  }
  for (double k : opt.stiffness) {
    if (!(k > 0.0)) throw CLI::ValidationError("--stiffness", "every stiffness must be > 0");
    for (LawKind law : motion::control::kAllLaws) {
      ScenarioConfig cfg = base;
      cfg.stiffness_nm_per_rad = k;
      const ScenarioResult r = motion::control::run_scenario(law, cfg);
      std::vector<std::string> cells{motion::control::law_name(law), std::to_string(static_cast<long>(k)),
                                     fmt(r.mse[0]), fmt(r.mse[1]), fmt(r.max_demanded_torque_nm),
                                     fmt(r.saturated_fraction), r.diverged ? "true" : "false"};
      if (opt.measured) cells.push_back(motion::control::describe_sensors(r.sensors));
      const char* sep = md ? " | " : "\t";
      if (md) std::cout << "| ";
      for (std::size_t i = 0; i < cells.size(); ++i) std::cout << (i ? sep : "") << cells[i];
      std::cout << (md ? " |\n" : "\n");
      if (!opt.plot_dir.empty()) write_plot(opt.plot_dir, r, opt.measured);
    }
  }
  return 0;
}

}  // namespace

void add_flexible_command(CLI::App& app) {
  auto opt = std::make_shared<FlexibleOptions>();
  CLI::App* sub = app.add_subcommand("flexible", "Elastic-joint laws (Sgc, Spm, Pba, Bcd, Egc, rigid CTC) on the study's scenario");
  sub->add_option("--stiffness", opt->stiffness, "Joint stiffnesses K1 = K2 (N m/rad), comma separated")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--format", opt->format, "tsv or md")->check(CLI::IsMember({"tsv", "md"}))->capture_default_str();
  sub->add_option("--plot", opt->plot_dir, "Write reference-vs-actual PNGs (gnuplot) into this folder");
  sub->add_flag("--measured", opt->measured, "Laws get sensor readings and an observer instead of the true state");
  sub->add_option("--rigid-feedback", opt->rigid_feedback, "What the rigid CTC baseline reads: link or motor")
      ->check(CLI::IsMember({"link", "motor"}))
      ->capture_default_str();
  sub->add_option("--seed", opt->seed, "Sensor noise seed")->capture_default_str();
  sub->callback([opt]() {
    const int rc = run(*opt);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}
