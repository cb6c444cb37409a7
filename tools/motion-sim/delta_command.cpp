// `motion-sim delta`: the delta report's study on the delta-3 itself.
#include "tools/motion-sim/delta_command.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "control/io/delta3_loader.hpp"
#include "tools/motion-sim/delta_study.hpp"

namespace {

using motion::sim::DeltaRun;

struct Claim {
  std::string text;
  bool holds;
  std::string evidence;
};

std::string sci(double x) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(3) << x;
  return os.str();
}

std::string fixed(double x, int digits = 3) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

/// "a beats b under c": the settled path error (rms after settle_s, mm) strictly lower. The
/// whole-run MSE is dominated by the start, 0.14 m off the circle by the report's choice.
Claim beats(const std::map<std::string, DeltaRun>& runs, const std::string& a, const std::string& ca,
            const std::string& b, const std::string& cb, const std::string& text) {
  const double ma = runs.at(a + "/" + ca).path_rms_mm;
  const double mb = runs.at(b + "/" + cb).path_rms_mm;
  return {text, ma < mb,
          a + "/" + ca + " " + fixed(ma) + " mm < " + b + "/" + cb + " " + fixed(mb) + " mm path rms"};
}

Claim bounded(const DeltaRun& r) {
  return {"robust stays bounded under coupling", r.finite && r.max_error_settled_rad <= r.ultimate_bound_rad,
          "max |e| after settling " + sci(r.max_error_settled_rad) + " rad <= ultimate bound sqrt(kappa(M)) sup|d| / (K Lambda) = " +
              sci(r.ultimate_bound_rad) + " rad"};
}

/// Data and a gnuplot script per condition, rendered to circle_<condition>.png: the platform's
/// path seen from above, desired against actual, one panel per law.
bool write_plots(const std::filesystem::path& dir, const std::map<std::string, DeltaRun>& runs) {
  bool ok = true;
  for (const auto& condition : motion::sim::delta_conditions()) {
    for (const auto& law : motion::sim::delta_laws()) {
      const DeltaRun& r = runs.at(law + "/" + condition);
      std::ofstream out(dir / (law + "_" + condition + ".tsv"));
      out << "# t_s\tx_d_mm\ty_d_mm\tz_d_mm\tx_mm\ty_mm\tz_mm\n" << std::setprecision(9);
      for (std::size_t k = 0; k < r.t_s.size(); ++k) {
        out << r.t_s[k];
        for (int i = 0; i < 3; ++i) out << '\t' << 1e3 * r.desired_m[i][k];
        for (int i = 0; i < 3; ++i) out << '\t' << 1e3 * r.actual_m[i][k];
        out << '\n';
      }
    }
    const std::filesystem::path script = dir / ("circle_" + condition + ".gp");
    {
      std::ofstream gp(script);
      gp << "set terminal pngcairo noenhanced size 1100,1000\n"
         << "set output '" << (dir / ("circle_" + condition + ".png")).string() << "'\n"
         << "set multiplot layout 2,2 title 'delta-3, the report''s circle, condition " << condition
         << " (seen from above, mm; grey: start transient)'\n"
         << "set size ratio -1\nset xrange [-160:160]\nset yrange [-160:160]\nset xlabel 'x (mm)'\nset ylabel 'y (mm)'\n";
      for (const auto& law : motion::sim::delta_laws()) {
        const std::string data = (dir / (law + "_" + condition + ".tsv")).string();
        gp << "set title '" << law << "'\nplot '" << data << "' u 2:3 w l lw 2 lc rgb 'black' t 'desired', '" << data
           << "' u ($1 < 2 ? $5 : 1/0):6 w l lc rgb 'grey' t 'actual, t < 2 s', '" << data
           << "' u ($1 >= 2 ? $5 : 1/0):6 w l lw 1.5 lc rgb 'red' t 'actual'\n";
      }
      gp << "unset multiplot\n";
      // The errors are millimetres on a 100 mm circle: their own plot, on a log scale.
      gp << "set output '" << (dir / ("path_error_" + condition + ".png")).string() << "'\n"
         << "set size noratio\nset autoscale\nset logscale y\nset xlabel 't (s)'\nset ylabel '|x - x_d| (mm)'\n"
         << "set title 'delta-3, path error, condition " << condition << "'\nplot ";
      for (std::size_t l = 0; l < motion::sim::delta_laws().size(); ++l) {
        const std::string& law = motion::sim::delta_laws()[l];
        gp << (l > 0 ? ", " : "") << "'" << (dir / (law + "_" + condition + ".tsv")).string()
           << "' u 1:(sqrt(($5-$2)**2 + ($6-$3)**2 + ($7-$4)**2)) w l lw 1.5 t '" << law << "'";
      }
      gp << "\n";
    }
    const std::string command = "gnuplot '" + script.string() + "'";
    ok = std::system(command.c_str()) == 0 && ok;
  }
  return ok;
}

int delta(const std::string& robot_file, const std::string& format, const std::string& plot_dir, double duration,
          unsigned long seed) {
  const motion::control::Delta3Robot robot = motion::control::load_delta3_robot(robot_file);
  motion::sim::DeltaOptions opt;
  opt.duration_s = duration;
  opt.seed = seed;
  opt.record = !plot_dir.empty();
  if (opt.record) std::filesystem::create_directories(plot_dir);

  const auto& laws = motion::sim::delta_laws();
  const auto& conditions = motion::sim::delta_conditions();
  std::map<std::string, DeltaRun> runs;
  std::size_t done = 0;
  for (const auto& condition : conditions) {
    for (const auto& law : laws) {
      DeltaRun run = motion::sim::run_delta(robot, law, condition, opt);
      ++done;
      std::cerr << "[" << done << "/" << laws.size() * conditions.size() << "] " << law << " / " << condition
                << ": path rms " << fixed(run.path_rms_mm) << " mm" << (run.finite ? "" : " (diverged)") << "\n";
      runs.emplace(law + "/" + condition, std::move(run));
    }
  }
  if (opt.record && !write_plots(plot_dir, runs)) std::cerr << "  plot failed (is gnuplot installed?)\n";

  const std::vector<Claim> claims = {
      beats(runs, "ctc", "ideal", "pid", "ideal", "ctc beats pid under ideal"),
      beats(runs, "adaptive", "noise_bias", "ctc", "noise_bias", "adaptive beats ctc under noise_bias"),
      beats(runs, "robust", "noise_bias", "ctc", "noise_bias", "robust beats ctc under noise_bias"),
      bounded(runs.at("robust/coupling")),
      beats(runs, "ctc", "ideal", "ctc", "simplified_model",
            "the report's simplified model (a) costs ctc: ctc loses with it")};

  std::ostream& out = std::cout;
  const bool md = format == "md";
  const std::string c = md ? "" : "# ";
  const std::string br = md ? "  \n" : "\n";
  out << c << "motion-sim delta: the delta report's study on the delta-3 (" << robot.name << ", " << robot_file
      << "); plant: rigid model (b) with friction, RK4" << (md ? "\n\n" : "\n");
  out << c << "trajectory: " << motion::sim::delta_trajectory_description() << br;
  out << c << "duration_s: " << duration << ", period_s: " << opt.period_s << ", plant RK4 substeps: " << opt.substeps
      << ", encoder: 17 bit, velocity: model-based observer on the laws' model; path errors after " << opt.settle_s
      << " s" << br;
  out << c << motion::sim::delta_design_description(robot, opt) << br;
  out << c << "noise seed: " << seed << br;
  for (const auto& condition : conditions) {
    out << c << "condition " << condition << ": " << motion::sim::delta_condition_description(condition) << br;
  }
  if (md) {
    out << "\n| law | condition | joint | mse (rad²) | path rms (mm) | path max (mm) |\n|---|---|---|---|---|---|\n";
  } else {
    out << "law\tcondition\tjoint\tmse\tpath_rms_mm\tpath_max_mm\n";
  }
  for (const auto& condition : conditions) {
    for (const auto& law : laws) {
      const DeltaRun& r = runs.at(law + "/" + condition);
      for (std::size_t j = 0; j < r.mse_rad2.size(); ++j) {
        if (md) {
          out << "| " << law << " | " << condition << " | " << j + 1 << " | " << sci(r.mse_rad2[j]) << " | "
              << fixed(r.path_rms_mm) << " | " << fixed(r.path_max_mm) << " |\n";
        } else {
          out << law << '\t' << condition << '\t' << j + 1 << '\t' << sci(r.mse_rad2[j]) << '\t' << fixed(r.path_rms_mm)
              << '\t' << fixed(r.path_max_mm) << '\n';
        }
      }
    }
  }
  bool all = true;
  if (md) out << "\n";
  for (const Claim& claim : claims) {
    out << c << (md ? "- " : "") << "check: " << claim.text << ": " << (claim.holds ? "yes" : "NO") << " ("
        << claim.evidence << ")\n";
    all = all && claim.holds;
  }
  if (opt.record) {
    out << c << "plots: " << (std::filesystem::path(plot_dir) / "circle_<condition>.png").string() << ", "
        << (std::filesystem::path(plot_dir) / "path_error_<condition>.png").string() << "\n";
  }
  return all ? 0 : 2;
}

}  // namespace

void add_delta_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("delta", "PID, computed torque, robust and adaptive CTC on the delta-3's circle");
  struct Options {
    std::string robot = std::string(MOTION_ROBOTS_DIR) + "/delta3.yaml";
    std::string format = "tsv";
    std::string plot_dir;
    double duration = 10.0;
    unsigned long seed = 1;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--robot", opt->robot, "the plant's robot file (kind: delta3)")->capture_default_str();
  cmd->add_option("--format", opt->format, "output format")->check(CLI::IsMember({"tsv", "md"}));
  cmd->add_option("--plot", opt->plot_dir, "write data, gnuplot scripts and circle PNGs into this directory");
  cmd->add_option("--duration", opt->duration, "simulated seconds per run")->check(CLI::Range(3.0, 60.0));
  cmd->add_option("--seed", opt->seed, "seed of the torque noise");
  cmd->callback([opt]() {
    const int rc = delta(opt->robot, opt->format, opt->plot_dir, opt->duration, opt->seed);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}
