// `motion-sim impedance`: the target impedance, contact and force targets on the UR5 and the delta-3.
#include "tools/motion-sim/impedance_command.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tools/motion-sim/impedance_study.hpp"

namespace {

using motion::sim::ImpedanceRow;
using motion::sim::ImpedanceStudyResult;
using motion::sim::RobotImpedanceStudy;

struct Check {
  std::string text;
  bool holds;
  std::string evidence;
};

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

double relative_error(const ImpedanceRow& row) { return std::abs(row.measured - row.target) / std::abs(row.target); }

const ImpedanceRow& row(const RobotImpedanceStudy& r, const std::string& quantity) {
  for (const ImpedanceRow& x : r.rows) {
    if (x.quantity == quantity) return x;
  }
  throw std::logic_error("impedance: no row " + quantity);
}

Check within(const RobotImpedanceStudy& r, const std::string& quantity, double tolerance) {
  const ImpedanceRow& x = row(r, quantity);
  const double e = relative_error(x);
  return {r.robot + " " + x.test + " " + quantity + " within " + fixed(100 * tolerance, 0) + " % of its target", e <= tolerance,
          fixed(100 * e, 2) + " %"};
}

std::vector<Check> checks(const RobotImpedanceStudy& r) {
  std::vector<Check> c = {within(r, "natural_frequency_rad_s", 0.03), within(r, "damping_ratio", 0.03),
                          within(r, "contact_force_n", 0.02), within(r, "force_tracking_n", 0.02)};
  c.push_back({r.robot + " force loop overshoot at most 20 % of its step", r.force_overshoot <= 0.2,
               fixed(100 * r.force_overshoot, 2) + " %"});
  // With joint friction the law does not know, the force loop still regulates the force.
  for (const ImpedanceRow& x : r.friction_rows) {
    if (x.quantity != "force_tracking_n") continue;
    const double e = relative_error(x);
    c.push_back({r.robot + " with unmodelled joint friction the force loop still holds f_d within 2 %", e <= 0.02,
                 fixed(100 * e, 2) + " %"});
  }
  // The case that should lose: without the sensor the apparent inertia is the arm's own.
  const double target = row(r, "natural_frequency_rad_s").target;
  const double off = std::abs(r.unmeasured_frequency_rad_s - target) / target;
  const double to_arm = std::abs(r.unmeasured_frequency_rad_s - r.arm_frequency_rad_s) / r.arm_frequency_rad_s;
  c.push_back({r.robot + " without a force sensor the step misses the target frequency (apparent inertia is the arm's)",
               off > 0.03 && to_arm < off,
               "measured " + fixed(r.unmeasured_frequency_rad_s, 2) + " rad/s, target " + fixed(target, 2) +
                   ", sqrt(K/Lambda_zz) of the arm " + fixed(r.arm_frequency_rad_s, 2)});
  return c;
}

void write_plot(const std::filesystem::path& dir, const RobotImpedanceStudy& r) {
  std::filesystem::create_directories(dir);
  const std::string stem = "impedance_" + r.robot + "_contact";
  const std::filesystem::path data = dir / (stem + ".tsv");
  {
    std::ofstream out(data);
    out << "# t_s\tforce_n\tsensed_n\ttarget_n\tpenetration_mm\n" << std::setprecision(9);
    for (std::size_t k = 0; k < r.trace.t_s.size(); ++k) {
      out << r.trace.t_s[k] << '\t' << r.trace.force_n[k] << '\t' << r.trace.sensed_n[k] << '\t' << r.trace.target_n[k]
          << '\t' << r.trace.penetration_mm[k] << '\n';
    }
  }
  const std::filesystem::path png = dir / (stem + ".png");
  const std::filesystem::path script = dir / (stem + ".gp");
  const ImpedanceRow& spring = row(r, "contact_force_n");
  {
    std::ofstream gp(script);
    gp << "set terminal pngcairo size 1100,750 noenhanced\n"
       << "set output '" << png.string() << "'\n"
       << "set multiplot layout 2,1 title '" << r.robot << " on a table: x_ref 5 mm behind the surface, then the force loop to "
       << row(r, "force_tracking_n").target << " N'\n"
       << "set grid\nset key right bottom\nset ylabel 'force on the tool, z (N)'\n"
       << "set arrow from 0.5, first " << spring.target << " to 3.0, first " << spring.target
       << " nohead dt 3 lw 2 lc rgb 'gray40' front\n"
       << "set label 'series spring K k d/(K + k) = " << fixed(spring.target, 2) << " N' at 1.0, first "
       << 0.87 * spring.target << " tc rgb 'gray40'\n"
       << "plot '" << data.string() << "' u 1:2 w l lw 3 lc rgb 'blue' t 'contact force (truth)', "
       << "'' u 1:3 w l lw 1 lc rgb 'orange' t 'F/T sensor (tared, at the tool)', "
       << "'' u 1:($4 > 0 ? $4 : 1/0) w l dt 2 lw 2 lc rgb 'red' t 'force target'\n"
       << "unset arrow\nunset label\nset xlabel 't (s)'\nset ylabel 'penetration (mm)'\n"
       << "plot '" << data.string() << "' u 1:5 w l lw 2 lc rgb 'dark-green' t 'penetration of the table'\n"
       << "unset multiplot\n";
  }
  const std::string cmd = "gnuplot '" + script.string() + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed on " + script.string());
  std::cerr << "plot: " << png.string() << "\n";
}

void print_rows(std::ostream& out, const std::vector<ImpedanceRow>& rows, bool md, const std::string& tsv_prefix) {
  for (const ImpedanceRow& x : rows) {
    if (md) {
      out << "| " << x.robot << " | " << x.test << " | " << x.quantity << " | " << fixed(x.target, 4) << " | "
          << fixed(x.measured, 4) << " |\n";
    } else {
      out << tsv_prefix << x.robot << '\t' << x.test << '\t' << x.quantity << '\t' << fixed(x.target, 4) << '\t'
          << fixed(x.measured, 4) << '\n';
    }
  }
}

int impedance(const std::string& format, const std::string& plot_dir, const std::string& robots, std::uint64_t seed) {
  motion::sim::ImpedanceStudyOptions opt;
  opt.robots_dir = robots;
  opt.seed = seed;
  opt.record = !plot_dir.empty();
  const ImpedanceStudyResult r = motion::sim::run_impedance_study(opt);
  if (!plot_dir.empty()) {
    for (const RobotImpedanceStudy& robot : r.robots) write_plot(plot_dir, robot);
  }

  const bool md = format == "md";
  std::ostream& out = std::cout;
  const std::string c = md ? "" : "# ";
  const std::string br = md ? "  \n" : "\n";
  out << c << "motion-sim impedance: Cartesian impedance M x'' + B x' + K x = F_ext on the UR5-like arm and the delta-3"
      << br;
  for (const std::string& line : r.setup) out << c << line << br;
  for (const RobotImpedanceStudy& robot : r.robots) {
    for (const std::string& line : robot.target) out << c << robot.robot << " target: " << line << br;
    out << c << robot.robot << " contact mode: sqrt((K + k_env)/M)*T = " << fixed(robot.contact_pole_times_period, 3) << br;
  }
  if (md) {
    out << "\n| robot | test | quantity | target | measured |\n|---|---|---|---|---|\n";
  } else {
    out << "robot\ttest\tquantity\ttarget\tmeasured\n";
  }
  for (const RobotImpedanceStudy& robot : r.robots) print_rows(out, robot.rows, md, "");
  if (md) {
    out << "\nThe same runs on a plant with joint friction the law does not model:\n\n"
        << "| robot | test | quantity | target | measured |\n|---|---|---|---|---|\n";
  }
  for (const RobotImpedanceStudy& robot : r.robots) print_rows(out, robot.friction_rows, md, "# with joint friction: ");
  bool all = true;
  if (md) out << "\n";
  for (const RobotImpedanceStudy& robot : r.robots) {
    for (const Check& check : checks(robot)) {
      out << c << (md ? "- " : "") << "check: " << check.text << ": " << (check.holds ? "yes" : "NO") << " ("
          << check.evidence << ")\n";
      all = all && check.holds;
    }
  }
  return all ? 0 : 2;
}

}  // namespace

void add_impedance_command(CLI::App& app) {
  struct Options {
    std::string format = "tsv";
    std::string plot_dir;
    std::string robots = MOTION_ROBOTS_DIR;
    std::uint64_t seed = 1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("impedance", "Cartesian impedance, contact and force targets on the UR5-like arm and the delta-3");
  sub->add_option("--format", opt->format, "tsv or md")->check(CLI::IsMember({"tsv", "md"}))->capture_default_str();
  sub->add_option("--plot", opt->plot_dir, "write the contact run (force and penetration over time) as a PNG here");
  sub->add_option("--robots", opt->robots, "folder with ur5.urdf (the plant), ur5.yaml (the law's model) and delta3.yaml")
      ->capture_default_str();
  sub->add_option("--seed", opt->seed, "seed of the force/torque sensor's noise")->capture_default_str();
  sub->callback([opt]() {
    const int rc = impedance(opt->format, opt->plot_dir, opt->robots, opt->seed);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}
