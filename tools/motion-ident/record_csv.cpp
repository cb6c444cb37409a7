#include "tools/motion-ident/record_csv.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "control/identification/identification_error.hpp"
#include "drivers/cia402/drive_state.hpp"

namespace motion::ident_tool {

void write_recording_csv(const std::string& path, const std::vector<std::string>& axes,
                         const std::vector<RecordedCycle>& cycles) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "cycle,t_s";
  for (const auto& a : axes) out << ',' << a << "_q," << a << "_qd," << a << "_tau," << a << "_ref," << a << "_ferr," << a << "_state";
  for (const auto& a : axes) out << ',' << a << "_tau_meas";
  out << '\n';
  out.precision(17);
  const rt::Nanos t0 = cycles.empty() ? 0 : cycles.front().t_k;
  for (const auto& c : cycles) {
    out << c.cycle << ',' << rt::to_seconds(c.t_k - t0);
    for (std::size_t i = 0; i < axes.size(); ++i) {
      out << ',' << c.q[i] << ',' << c.qd[i] << ',' << c.tau[i] << ',' << c.ref[i] << ',' << c.ferr[i] << ','
          << static_cast<int>(c.drive_state[i]);
    }
    for (std::size_t i = 0; i < axes.size(); ++i) out << ',' << c.tau_measured[i];
    out << '\n';
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::vector<std::string> axes_in(const std::map<std::string, std::size_t>& columns) {
  std::vector<std::string> out;
  for (const auto& [name, index] : columns) {
    if (name.size() > 2 && name.compare(name.size() - 2, 2, "_q") == 0) out.push_back(name.substr(0, name.size() - 2));
  }
  return out;
}

}  // namespace

ident::Recording read_recording_csv(const std::string& path, const std::vector<std::string>& axes) {
  std::ifstream in(path);
  if (!in) throw ident::IdentificationError(path + ": cannot read the recording");
  std::string line;
  if (!std::getline(in, line)) throw ident::IdentificationError(path + ": empty file");
  std::map<std::string, std::size_t> columns;
  {
    const std::vector<std::string> header = split(line);
    for (std::size_t c = 0; c < header.size(); ++c) columns[header[c]] = c;
  }
  const auto column = [&](const std::string& name) {
    const auto it = columns.find(name);
    if (it == columns.end()) {
      std::string have;
      for (const auto& a : axes_in(columns)) have += (have.empty() ? "" : ", ") + a;
      throw ident::IdentificationError(path + ": no column '" + name + "': the recording's axes are [" + have +
                                       "], not the robot's joints");
    }
    return it->second;
  };
  const std::size_t cycle_col = column("cycle"), time_col = column("t_s");
  const std::size_t n = axes.size();
  if (axes_in(columns).size() != n) {
    throw ident::IdentificationError(path + ": the recording has " + std::to_string(axes_in(columns).size()) + " axes, the robot " +
                                     std::to_string(n) + " joints");
  }
  std::vector<std::size_t> q_col(n), tau_col(n), state_col(n), ref_col(n);
  bool measured = true;
  bool referenced = true;
  for (std::size_t i = 0; i < n; ++i) referenced = referenced && columns.count(axes[i] + "_ref") > 0;
  for (std::size_t i = 0; i < n; ++i) measured = measured && columns.count(axes[i] + "_tau_meas") > 0;
  for (std::size_t i = 0; i < n; ++i) {
    q_col[i] = column(axes[i] + "_q");
    tau_col[i] = column(axes[i] + (measured ? "_tau_meas" : "_tau"));
    state_col[i] = column(axes[i] + "_state");
    if (referenced) ref_col[i] = column(axes[i] + "_ref");
  }

  std::vector<std::vector<double>> q, tau, ref;
  std::vector<double> times;
  ident::Recording r;
  r.joints = axes;
  r.torque_timing = measured ? ident::TorqueTiming::kMeasured : ident::TorqueTiming::kCommanded;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    const auto number = [&](std::size_t c) {
      if (c >= cells.size()) throw ident::IdentificationError(path + ":" + std::to_string(line_no) + ": too few columns");
      const char* text = cells[c].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text, &end);
      if (end == text || *end != '\0') {
        throw ident::IdentificationError(path + ":" + std::to_string(line_no) + ": column " + std::to_string(c + 1) + ": '" +
                                         cells[c] + "' is not a number");
      }
      return v;
    };
    r.cycle.push_back(static_cast<std::uint64_t>(number(cycle_col)));
    times.push_back(number(time_col));
    std::vector<double> qr(n), tr(n), rr(referenced ? n : 0);
    bool enabled = true;
    for (std::size_t i = 0; i < n; ++i) {
      qr[i] = number(q_col[i]);
      tr[i] = number(tau_col[i]);
      if (referenced) rr[i] = number(ref_col[i]);
      enabled = enabled && static_cast<int>(number(state_col[i])) == static_cast<int>(drivers::cia402::DriveState::kOperationEnabled);
    }
    q.push_back(qr);
    tau.push_back(tr);
    ref.push_back(rr);
    r.enabled.push_back(enabled);
  }
  const auto rows = static_cast<Eigen::Index>(q.size());
  if (rows < 2) throw ident::IdentificationError(path + ": fewer than two cycles recorded");
  r.position_rad.resize(rows, static_cast<Eigen::Index>(n));
  r.torque_nm.resize(rows, static_cast<Eigen::Index>(n));
  if (referenced) r.reference_rad.resize(rows, static_cast<Eigen::Index>(n));
  for (Eigen::Index k = 0; k < rows; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      r.position_rad(k, static_cast<Eigen::Index>(i)) = q[static_cast<std::size_t>(k)][i];
      r.torque_nm(k, static_cast<Eigen::Index>(i)) = tau[static_cast<std::size_t>(k)][i];
      if (referenced) r.reference_rad(k, static_cast<Eigen::Index>(i)) = ref[static_cast<std::size_t>(k)][i];
    }
  }
  // The period: the smallest time step over one cycle number (gaps span several).
  double period = 0.0;
  for (Eigen::Index k = 1; k < rows; ++k) {
    const auto dc = r.cycle[static_cast<std::size_t>(k)] - r.cycle[static_cast<std::size_t>(k - 1)];
    if (dc == 1) {
      const double dt = times[static_cast<std::size_t>(k)] - times[static_cast<std::size_t>(k - 1)];
      if (dt > 0.0 && (period == 0.0 || dt < period)) period = dt;
    }
  }
  if (!(period > 0.0)) throw ident::IdentificationError(path + ": no two consecutive cycles to tell the period");
  // Round to the nanosecond grid the cycle runs on (the CSV's times are printed in seconds).
  r.period_s = static_cast<double>(std::llround(period * 1e9)) * 1e-9;
  return r;
}

}  // namespace motion::ident_tool
