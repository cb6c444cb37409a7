#include "tools/motionctl/recording.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace motion::motionctl {

void write_csv(const std::string& path, const std::vector<std::string>& axis_names,
               const std::vector<dds::CycleTelemetry>& cycles) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "cycle,t_s";
  for (const auto& n : axis_names) out << ',' << n << "_q," << n << "_qd," << n << "_tau," << n << "_ref," << n << "_ferr," << n << "_state";
  // The drives' torque readings after every axis's block, so the six-column blocks plot_csv
  // reads stay where they are (motion-ident writes and reads the same layout).
  for (const auto& n : axis_names) out << ',' << n << "_tau_meas";
  out << '\n';
  out.precision(17);
  const rt::Nanos t0 = cycles.empty() ? 0 : cycles.front().t_k;
  for (const auto& c : cycles) {
    out << c.cycle << ',' << rt::to_seconds(c.t_k - t0);
    for (std::size_t i = 0; i < axis_names.size(); ++i) {
      const dds::AxisTelemetry& a = c.axes[i];
      out << ',' << a.position_rad << ',' << a.velocity_rad_s << ',' << a.torque_nm << ',' << a.reference_rad << ','
          << a.following_error_rad << ',' << static_cast<int>(a.drive_state);
    }
    for (std::size_t i = 0; i < axis_names.size(); ++i) out << ',' << c.axes[i].torque_measured_nm;
    out << '\n';
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

namespace {

std::vector<std::string> header_axes(const std::string& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("cannot read " + csv);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> axes;
  std::stringstream ss(header);
  std::string column;
  while (std::getline(ss, column, ',')) {
    const std::string suffix = "_q";
    if (column.size() > suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0) {
      axes.push_back(column.substr(0, column.size() - suffix.size()));
    }
  }
  if (axes.empty()) throw std::runtime_error(csv + " is not a motionctl recording (no <axis>_q columns)");
  return axes;
}

// gnuplot string literal: single quotes, doubled inside.
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void plot_csv(const std::string& csv, const std::string& png) {
  const auto axes = header_axes(csv);
  std::ostringstream script;
  script << "set datafile separator ','\n"
         << "set terminal pngcairo size 1200,800\n"
         << "set output " << quote(png) << "\n"
         << "set multiplot layout 2,1\n"
         << "set grid\nset key outside right\n"
         << "set title 'tracking'\nset ylabel 'position (rad)'\n"
         << "plot ";
  // Column layout from write_csv: 2 leading columns, then 6 per axis.
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::size_t base = 3 + 6 * i;
    script << (i ? ", " : "") << quote(csv) << " using 2:" << base + 3 << " every ::1 with lines title " << quote(axes[i] + " ref")
           << ", " << quote(csv) << " using 2:" << base << " every ::1 with lines title " << quote(axes[i] + " q");
  }
  script << "\nset title 'following error'\nset ylabel 'error (rad)'\nset xlabel 'time (s)'\nplot ";
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::size_t base = 3 + 6 * i;
    script << (i ? ", " : "") << quote(csv) << " using 2:" << base + 4 << " every ::1 with lines title " << quote(axes[i]);
  }
  script << "\nunset multiplot\n";

  FILE* gp = popen("gnuplot 2>&1", "w");
  if (gp == nullptr) throw std::runtime_error("cannot run gnuplot");
  const std::string text = script.str();
  std::fwrite(text.data(), 1, text.size(), gp);
  const int status = pclose(gp);
  if (status != 0) throw std::runtime_error("gnuplot failed (status " + std::to_string(status) + ")");
}

}  // namespace motion::motionctl
