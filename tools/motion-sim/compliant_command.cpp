// `motion-sim compliant`: the compliant-sensor study.
#include "tools/motion-sim/compliant_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "control/compliant/compliant_chain_scenario.hpp"
#include "control/compliant/compliant_study.hpp"
#include "control/io/feedforward_file.hpp"
#include "control/io/urdf_loader.hpp"

namespace {

using motion::control::PathTrace;
using motion::control::StudyResult;

struct CompliantOptions {
  std::string carrier = "gantry";
  std::string robots = MOTION_ROBOTS_DIR;
  std::string format = "tsv";
  std::string plot_dir;
  std::string save;
  int iterations = 8;
  int tool_order = 4;
  int robot_max_na = 4;
  double interface_filter_ms = 0.0;
  double wrist_rotor = motion::control::kChainArmatureWrist;
  std::uint64_t seed = 1;
};

std::string number(double v) {
  std::ostringstream os;
  os << std::setprecision(5) << v;
  return os.str();
}

void write_path_data(const std::filesystem::path& file, const PathTrace& t) {
  std::ofstream out(file);
  out << "# t_s s_x_mm s_z_mm tilt_y_mrad e_x_mm e_z_mm |e|_mm target_z_mm\n" << std::setprecision(7);
  for (Eigen::Index k = 0; k < t.t_s.size(); ++k) {
    out << t.t_s[k] << ' ' << 1e3 * t.displacement(0, k) << ' ' << 1e3 * t.displacement(2, k) << ' '
        << 1e3 * t.displacement(4, k) << ' ' << 1e3 * t.error_m(0, k) << ' ' << 1e3 * t.error_m(2, k) << ' '
        << 1e3 * t.error_m.col(k).norm() << ' ' << 1e3 * (t.target_m(2, k) - t.target_m(2, 0)) << '\n';
  }
}

void run_gnuplot(const std::filesystem::path& script) {
  const std::string cmd = "gnuplot '" + script.string() + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed on " + script.string());
}

/// The reference experiment's Figures 5 and 6, ours: displacement (top) and control error (bottom) of one run.
void plot_path(const std::filesystem::path& dir, const std::string& stem, const std::string& title, const PathTrace& t) {
  const std::filesystem::path data = dir / (stem + ".dat");
  write_path_data(data, t);
  const std::filesystem::path script = dir / (stem + ".gp");
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 1000,750 noenhanced\n"
     << "set output '" << (dir / (stem + ".png")).string() << "'\n"
     << "set multiplot layout 2,1 title '" << title << "'\n"
     << "set grid\nset ylabel 'displacement (mm, mrad)'\nset y2label 'path z (mm)'\nset y2tics\n"
     << "plot '" << data.string() << "' u 1:3 w l lw 2 t 's_z (mm)', '' u 1:2 w l t 's_x (mm)', "
     << "'' u 1:4 w l t 'tilt about y (mrad)', '' u 1:8 axes x1y2 w l dt 2 lc rgb 'gray' t 'x_t,z (right)'\n"
     << "unset y2tics\nunset y2label\nset xlabel 't (s)'\nset ylabel 'error x_a + s_a - x_t (mm)'\n"
     << "plot '" << data.string() << "' u 1:6 w l lw 2 t 'e_z', '' u 1:5 w l t 'e_x', '' u 1:7 w l lc rgb 'black' t '|e|'\n"
     << "unset multiplot\n";
  gp.close();
  run_gnuplot(script);
}

void plot_force(const std::filesystem::path& dir, const std::string& prefix, const StudyResult& r, double desired_n) {
  const std::filesystem::path data = dir / (prefix + "_force.dat");
  {
    std::ofstream out(data);
    out << "# t_s force_n sensed_n arm_z_mm command_z_mm\n" << std::setprecision(7);
    for (const auto& s : r.force_trace) {
      out << s.t_s << ' ' << s.force_n << ' ' << s.sensed_force_n << ' ' << 1e3 * s.arm_z_m << ' ' << 1e3 * s.command_z_m
          << '\n';
    }
  }
  const std::filesystem::path script = dir / (prefix + "_force.gp");
  std::ofstream gp(script);
  gp << "set terminal pngcairo size 1000,500 noenhanced\n"
     << "set output '" << (dir / (prefix + "_force.png")).string() << "'\n"
     << "set title 'pose-based force control on the table (f_d = " << desired_n << " N)'\n"
     << "set grid\nset xlabel 't (s)'\nset ylabel 'force on the tool, z (N)'\n"
     << "plot '" << data.string() << "' u 1:2 w l lw 2 t 'contact force (true)', '' u 1:3 w l t 'sensed', " << desired_n
     << " w l dt 2 t 'f_d'\n";
  gp.close();
  run_gnuplot(script);
}

int run(const CompliantOptions& opt) {
  motion::control::StudyOptions so;
  so.tool_iterations = opt.iterations;
  so.seed = opt.seed;
  so.interface_filter_s = 1e-3 * opt.interface_filter_ms;
  so.tool_order = opt.tool_order;
  so.robot_max_na = opt.robot_max_na;
  so.record = !opt.plot_dir.empty();
  const bool chain = opt.carrier == "chain";
  const StudyResult r = chain ? motion::control::run_compliant_chain_study(so, motion::control::load_urdf(opt.robots + "/ur5.urdf"),
                                                                         opt.wrist_rotor)
                              : motion::control::run_compliant_study(so);

  const bool md = opt.format == "md";
  const std::string c = md ? "" : "# ";
  const std::string br = md ? "  \n" : "\n";
  std::ostream& out = std::cout;
  out << c << "motion-sim compliant: force control through a compliant sensor and the adaptive feedforward" << br;
  if (chain) out << c << "carrier: the 6-axis chain (" << opt.robots << "/ur5.urdf)" << br;
  out
      << c << "interface low-pass: " << (opt.interface_filter_ms > 0.0 ? number(opt.interface_filter_ms) + " ms" : "none")
      << br
      << c << "end-effector IIR order n_a = n_b = " << opt.tool_order << br
      << c << "every model below is identified from the cell's own runs; seed " << opt.seed << br;
  for (const auto& n : r.notes) out << c << n << br;
  if (md) {
    out << "\n| experiment | iteration | metric | value |\n|---|---|---|---|\n";
  } else {
    out << "experiment\titeration\tmetric\tvalue\n";
  }
  for (const auto& row : r.rows) {
    if (md) {
      out << "| " << row.experiment << " | " << row.iteration << " | " << row.metric << " | " << number(row.value) << " |\n";
    } else {
      out << row.experiment << '\t' << row.iteration << '\t' << row.metric << '\t' << number(row.value) << '\n';
    }
  }
  if (md) out << '\n';
  bool all = r.complete;
  if (!r.complete) out << c << (md ? "- " : "") << "check: the study stopped: a fit was refused (see above)\n";
  for (const auto& claim : r.claims) {
    out << c << (md ? "- " : "") << "check: " << claim.text << ": " << (claim.holds ? "yes" : "NO") << " (" << claim.evidence
        << ")\n";
    all = all && claim.holds;
  }

  if (!opt.plot_dir.empty() && r.complete) {
    const std::filesystem::path dir(opt.plot_dir);
    std::filesystem::create_directories(dir);
    const std::string prefix = chain ? "compliant_chain" : "compliant";
    plot_path(dir, prefix + "_fig5_before", "back-and-forth along z without end-effector feedforward (iteration 0)",
              r.before);
    plot_path(dir, prefix + "_fig6_after",
              "back-and-forth along z after learning (the kept run: iteration " + std::to_string(r.kept_iteration) +
                  " of " + std::to_string(opt.iterations) + ")",
              r.after);
    plot_path(dir, prefix + "_unseen_before", "unseen path without end-effector feedforward", r.unseen_before);
    plot_path(dir, prefix + "_unseen_after", "unseen path with the regressed filter (eq. 10)", r.unseen_after);
    plot_force(dir, prefix, r, 40.0);
  }
  if (!opt.save.empty()) {
    if (!r.complete) throw std::runtime_error("nothing learned to save: the study stopped at a refused fit");
    motion::control::save_feedforward(opt.save, r.feedforward);
    std::cerr << "motion-sim compliant: learned feedforward written to " << opt.save << "\n";
  }
  return all ? 0 : 2;
}

}  // namespace

void add_compliant_command(CLI::App& app) {
  auto opt = std::make_shared<CompliantOptions>();
  CLI::App* sub = app.add_subcommand("compliant", "Force control via pose and the adaptive FIR/IIR feedforward (compliant sensor)");
  sub->add_option("--carrier", opt->carrier, "What carries the sensor: the Cartesian gantry or the 6-axis chain (UR5)")
      ->check(CLI::IsMember({"gantry", "chain"}))
      ->capture_default_str();
  sub->add_option("--robots", opt->robots, "Folder with ur5.urdf (the chain carrier's arm)")->capture_default_str();
  sub->add_option("--format", opt->format, "tsv or md")->check(CLI::IsMember({"tsv", "md"}))->capture_default_str();
  sub->add_option("--plot", opt->plot_dir, "Write displacement/error PNGs before and after adaptation (gnuplot) here");
  sub->add_option("--save", opt->save, "Write the learned feedforward (YAML) for a group to load");
  sub->add_option("--iterations", opt->iterations, "End-effector test runs after the first on the back-and-forth path")
      ->check(CLI::Range(1, 50))
      ->capture_default_str();
  sub->add_option("--tool-order", opt->tool_order, "n_a = n_b of the end-effector IIR model")
      ->check(CLI::Range(1, 12))
      ->capture_default_str();
  sub->add_option("--robot-max-na", opt->robot_max_na,
                  "Robot level: the highest output order its model is chosen from (-1: the FIR model only, as published)")
      ->check(CLI::Range(-1, 8))
      ->capture_default_str();
  sub->add_option("--interface-filter-ms", opt->interface_filter_ms,
                  "First-order low-pass in the robot's command interface (ms), as the reference experiment's robot had")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  sub->add_option("--seed", opt->seed, "Sensor noise seed")->capture_default_str();
  sub->add_option("--wrist-rotor", opt->wrist_rotor,
                  "Chain carrier: the wrist joints' reflected rotor inertia (kg m^2), to study what the wrist's inertia does")
      ->check(CLI::Range(0.01, 10.0))
      ->capture_default_str();
  sub->callback([opt]() {
    const int rc = run(*opt);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}
