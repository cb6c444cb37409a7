// `motion-sim tracking`: the delta report's comparison on the 2-link arm.
#include "tools/motion-sim/tracking_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "tools/motion-sim/tracking_study.hpp"

namespace {

using motion::sim::TrackingRun;

double total_mse(const TrackingRun& r) {
  double s = 0.0;
  for (double m : r.mse_rad2) s += m;
  return s;
}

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

/// "a beats b under c": total MSE over the joints strictly lower.
Claim beats(const std::map<std::string, TrackingRun>& runs, const std::string& a, const std::string& b,
            const std::string& condition) {
  const double ma = total_mse(runs.at(a + "/" + condition));
  const double mb = total_mse(runs.at(b + "/" + condition));
  return {a + " beats " + b + " under " + condition, ma < mb, a + " " + sci(ma) + " < " + b + " " + sci(mb)};
}

/// a's edge over b under c: how many times lower a's total MSE is.
double edge(const std::map<std::string, TrackingRun>& runs, const std::string& a, const std::string& b,
            const std::string& condition) {
  return total_mse(runs.at(b + "/" + condition)) / total_mse(runs.at(a + "/" + condition));
}

/// "a's edge over b is smaller under `worse` than under `better`": the advantage a law draws
/// from its model shrinks where the model no longer matches the world.
Claim edge_shrinks(const std::map<std::string, TrackingRun>& runs, const std::string& a, const std::string& b,
                   const std::string& better, const std::string& worse) {
  const double eb = edge(runs, a, b, better), ew = edge(runs, a, b, worse);
  std::ostringstream ev;
  ev << std::setprecision(3) << "x" << eb << " under " << better << " > x" << ew << " under " << worse;
  return {a + "'s edge over " + b + " shrinks from " + better + " to " + worse, ew < eb, ev.str()};
}

bool write_plot(const std::filesystem::path& dir, const TrackingRun& run) {
  const std::string stem = run.law + "_" + run.condition;
  const std::filesystem::path data = dir / (stem + ".tsv");
  {
    std::ofstream out(data);
    out << "# t_s\tref_q1\tq1\tref_q2\tq2\n" << std::setprecision(9);
    for (std::size_t k = 0; k < run.t_s.size(); ++k) {
      out << run.t_s[k];
      for (std::size_t j = 0; j < run.reference.size(); ++j) out << '\t' << run.reference[j][k] << '\t' << run.actual[j][k];
      out << '\n';
    }
  }
  FILE* gp = popen("gnuplot", "w");
  if (gp == nullptr) return false;
  const std::string png = (dir / (stem + ".png")).string();
  std::fprintf(gp,
               "set terminal pngcairo size 1000,600\nset output '%s'\nset multiplot layout 2,1 title '%s / %s'\n"
               "set ylabel 'q1 (rad)'\nplot '%s' u 1:2 w l t 'reference', '' u 1:3 w l t 'actual'\n"
               "set ylabel 'q2 (rad)'\nset xlabel 't (s)'\nplot '%s' u 1:4 w l t 'reference', '' u 1:5 w l t 'actual'\n"
               "unset multiplot\n",
               png.c_str(), run.law.c_str(), run.condition.c_str(), data.string().c_str(), data.string().c_str());
  return pclose(gp) == 0;
}

int tracking(const std::string& format, const std::string& plot_dir, double duration, unsigned long seed) {
  motion::sim::TrackingOptions opt;
  opt.duration_s = duration;
  opt.seed = seed;
  opt.record = !plot_dir.empty();
  if (opt.record) std::filesystem::create_directories(plot_dir);

  const auto& laws = motion::sim::tracking_laws();
  const auto& conditions = motion::sim::tracking_conditions();
  std::map<std::string, TrackingRun> runs;
  const std::size_t total = laws.size() * conditions.size();
  std::size_t done = 0;
  for (const auto& condition : conditions) {
    for (const auto& law : laws) {
      TrackingRun run = motion::sim::run_tracking(law, condition, opt);
      ++done;
      std::cerr << "[" << done << "/" << total << "] " << law << " / " << condition << ": mse " << sci(total_mse(run))
                << " rad^2" << (run.finite ? "" : " (diverged)") << "\n";
      if (opt.record && !write_plot(plot_dir, run)) std::cerr << "  plot failed (is gnuplot installed?)\n";
      runs.emplace(law + "/" + condition, std::move(run));
    }
  }

  // What each law should do, by the theory of its design, computed from the runs:
  //  - with an exact model, computed torque beats PID;
  //  - inside the robust law's class (bias, the modelled coupling) robust and adaptive beat
  //    computed torque;
  //  - beyond the class the robust law's correction is capped at rho: adaptive, uncapped, beats it;
  //  - a heavier forearm is partly a torque scale and a bias: adaptive beats computed torque;
  //  - computed torque pays for every model error (payload, friction, the coupling in no model):
  //    its edge over PID, which relies on no model, shrinks under each;
  //  - adaptation helps less where the world has what its regressor lacks (coupling 2 -> 1,
  //    friction's sign) than where the regressor matches (coupling 1 -> 2).
  // Slotine-Li guarantees the tracking error, not the estimates: without persistent excitation
  // they need not reach the true parameters, so they are printed, not checked.
  std::vector<Claim> claims = {beats(runs, "ctc", "pid", "ideal"),
                               beats(runs, "adaptive", "ctc", "noise_bias"),
                               beats(runs, "robust", "ctc", "noise_bias"),
                               beats(runs, "adaptive", "ctc", "coupling"),
                               beats(runs, "robust", "ctc", "coupling"),
                               beats(runs, "adaptive", "robust", "bias_beyond_bound"),
                               beats(runs, "adaptive", "ctc", "payload"),
                               edge_shrinks(runs, "ctc", "pid", "ideal", "payload"),
                               edge_shrinks(runs, "ctc", "pid", "ideal", "friction"),
                               edge_shrinks(runs, "ctc", "pid", "ideal", "unmodelled_coupling"),
                               edge_shrinks(runs, "adaptive", "ctc", "coupling", "unmodelled_coupling"),
                               edge_shrinks(runs, "adaptive", "ctc", "coupling", "friction")};

  std::ostream& out = std::cout;
  const bool md = format == "md";
  const std::string c = md ? "" : "# ";
  out << c << "motion-sim tracking: the foundation's rigid 2-link arm (with rotors), laws on the nominal chain model\n";
  if (md) out << "\n";
  out << c << "trajectory: " << motion::sim::tracking_trajectory_description() << (md ? "  \n" : "\n");
  out << c << "duration_s: " << duration << ", period_s: " << opt.period_s << ", plant RK4 substeps: " << opt.substeps
      << ", encoder: 17 bit, velocity: model-based observer" << (md ? "  \n" : "\n");
  out << c << "noise seed: " << seed << (md ? "  \n" : "\n");
  out << c << motion::sim::robust_uncertainty_description() << (md ? "  \n" : "\n");
  for (const auto& condition : conditions) {
    out << c << "condition " << condition << ": " << motion::sim::tracking_condition_description(condition)
        << (md ? "  \n" : "\n");
  }
  if (md) {
    out << "\n| law | condition | joint | mse (rad²) | max abs tau (N m) | after 1 s (N m) |\n|---|---|---|---|---|---|\n";
  } else {
    out << "law\tcondition\tjoint\tmse\tmax_abs_tau_nm\tmax_abs_tau_after_1s_nm\n";
  }
  for (const auto& condition : conditions) {
    for (const auto& law : laws) {
      const TrackingRun& r = runs.at(law + "/" + condition);
      for (std::size_t j = 0; j < r.mse_rad2.size(); ++j) {
        if (md) {
          out << "| " << law << " | " << condition << " | " << j + 1 << " | " << sci(r.mse_rad2[j]) << " | "
              << std::fixed << std::setprecision(2) << r.max_tau_nm[j] << " | " << r.max_tau_settled_nm[j]
              << std::defaultfloat << " |\n";
        } else {
          out << law << '\t' << condition << '\t' << j + 1 << '\t' << sci(r.mse_rad2[j]) << '\t' << std::fixed
              << std::setprecision(2) << r.max_tau_nm[j] << '\t' << r.max_tau_settled_nm[j] << std::defaultfloat
              << '\n';
        }
      }
    }
  }
  if (md) out << "\n";
  for (const auto& condition : conditions) {
    const auto& e = runs.at("adaptive/" + condition).estimate;
    if (e.size() != 5) continue;
    out << c << (md ? "- " : "") << "adaptive estimate under " << condition << ": scale [" << e[0] << ", " << e[1]
        << "], bias [" << e[2] << ", " << e[3] << "] N m, coupling " << e[4] << " N m s/rad" << (md ? "  \n" : "\n");
  }
  bool all = true;
  if (md) out << "\n";
  for (const Claim& claim : claims) {
    out << c << (md ? "- " : "") << "check: " << claim.text << ": " << (claim.holds ? "yes" : "NO") << " (" << claim.evidence
        << ")\n";
    all = all && claim.holds;
  }
  return all ? 0 : 2;
}

}  // namespace

void add_tracking_command(CLI::App& app) {
  CLI::App* track = app.add_subcommand("tracking", "PID, computed torque, robust and adaptive CTC on the 2-link arm");
  struct Options {
    std::string format = "tsv";
    std::string plot_dir;
    double duration = 12.0;
    unsigned long seed = 1;
  };
  auto opt = std::make_shared<Options>();
  track->add_option("--format", opt->format, "output format")->check(CLI::IsMember({"tsv", "md"}));
  track->add_option("--plot", opt->plot_dir, "write reference-vs-actual PNGs (gnuplot) into this directory");
  track->add_option("--duration", opt->duration, "simulated seconds per run")->check(CLI::Range(1.0, 45.0));
  track->add_option("--seed", opt->seed, "seed of the torque noise");
  track->callback([opt]() {
    const int rc = tracking(opt->format, opt->plot_dir, opt->duration, opt->seed);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}
