#include "control/identification/identification_samples.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/identification/zero_phase_filter.hpp"

namespace motion::ident {

double cutoff_for(const SampleOptions& o, double period_s) {
  return o.cutoff_hz > 0.0 ? o.cutoff_hz : 0.4 / (period_s * std::max(o.decimation, 1));
}

namespace {

struct Segment {
  Eigen::Index begin, end;  // [begin, end) rows of the recording
};

/// τ at the position instants: a half-cycle shift by linear interpolation inside the segment.
Eigen::MatrixXd aligned_torque(const Recording& r, const Segment& s) {
  const Eigen::Index n = s.end - s.begin;
  const Eigen::MatrixXd raw = r.torque_nm.middleRows(s.begin, n);
  Eigen::MatrixXd out(n, raw.cols());
  for (Eigen::Index k = 0; k < n; ++k) {
    // Commanded: τ_k stands for t_k + T/2, so t_k lies halfway between τ_{k−1} and τ_k.
    // Measured: τ_k stands for t_k − T/2, so t_k lies halfway between τ_k and τ_{k+1}.
    const Eigen::Index other = r.torque_timing == TorqueTiming::kCommanded ? std::max<Eigen::Index>(k - 1, 0)
                                                                            : std::min<Eigen::Index>(k + 1, n - 1);
    out.row(k) = 0.5 * (raw.row(k) + raw.row(other));
  }
  return out;
}

}  // namespace

IdentificationSamples prepare_samples(const Recording& r, const SampleOptions& o, SampleReport& report) {
  const Eigen::Index rows = r.rows();
  const Eigen::Index n = r.position_rad.cols();
  if (r.torque_nm.rows() != rows || r.torque_nm.cols() != n || static_cast<Eigen::Index>(r.cycle.size()) != rows ||
      static_cast<Eigen::Index>(r.enabled.size()) != rows) {
    throw std::invalid_argument("recording: columns of different lengths");
  }
  const bool with_reference = r.reference_rad.size() > 0;
  if (with_reference && (r.reference_rad.rows() != rows || r.reference_rad.cols() != n)) {
    throw std::invalid_argument("recording: the reference has another shape than the positions");
  }
  if (o.decimation < 1) throw std::invalid_argument("samples: decimation must be at least 1");
  const ZeroPhaseLowPass filter(cutoff_for(o, r.period_s), 1.0 / r.period_s);
  const Eigen::Index edge = filter.settling_samples();

  report = SampleReport{};
  report.cutoff_hz = cutoff_for(o, r.period_s);
  std::vector<Segment> segments;
  Eigen::Index start = -1;
  const auto close = [&](Eigen::Index end) {
    if (start < 0) return;
    if (end - start > 2 * edge + 2) {
      segments.push_back({start, end});
    } else {
      ++report.short_segments;
    }
    start = -1;
  };
  for (Eigen::Index k = 0; k < rows; ++k) {
    const bool finite = r.position_rad.row(k).allFinite() && r.torque_nm.row(k).allFinite() &&
                        (!with_reference || r.reference_rad.row(k).allFinite());
    if (!finite) report.nan_cycles.push_back(r.cycle[static_cast<std::size_t>(k)]);
    if (finite && !r.enabled[static_cast<std::size_t>(k)]) ++report.disabled_rows;
    const bool usable = finite && r.enabled[static_cast<std::size_t>(k)];
    const bool continues = start >= 0 && r.cycle[static_cast<std::size_t>(k)] == r.cycle[static_cast<std::size_t>(k - 1)] + 1;
    if (!usable || (start >= 0 && !continues)) close(k);
    if (usable && start < 0) start = k;
  }
  close(rows);
  report.segments = segments.size();

  IdentificationSamples out;
  std::vector<Eigen::MatrixXd> q_parts, qd_parts, qdd_parts, tau_parts, qr_parts, qdr_parts, qddr_parts;
  Eigen::Index total = 0;
  for (const Segment& s : segments) {
    Eigen::MatrixXd q = r.position_rad.middleRows(s.begin, s.end - s.begin);
    Eigen::MatrixXd tau = aligned_torque(r, s);
    filter.apply(q);
    filter.apply(tau);
    Eigen::MatrixXd qd, qdd, qr, qdr, qddr;
    central_derivatives(q, r.period_s, qd, qdd);
    if (with_reference) {
      qr = r.reference_rad.middleRows(s.begin, s.end - s.begin);
      filter.apply(qr);
      central_derivatives(qr, r.period_s, qdr, qddr);
    }
    std::vector<Eigen::Index> keep;
    for (Eigen::Index k = edge; k < q.rows() - edge; k += o.decimation) keep.push_back(k);
    const auto m = static_cast<Eigen::Index>(keep.size());
    const Eigen::Index mr = with_reference ? m : 0;
    Eigen::MatrixXd qk(m, n), qdk(m, n), qddk(m, n), tauk(m, n), qrk(mr, n), qdrk(mr, n), qddrk(mr, n);
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::Index k = keep[static_cast<std::size_t>(i)];
      qk.row(i) = q.row(k);
      qdk.row(i) = qd.row(k);
      qddk.row(i) = qdd.row(k);
      tauk.row(i) = tau.row(k);
      if (with_reference) {
        qrk.row(i) = qr.row(k);
        qdrk.row(i) = qdr.row(k);
        qddrk.row(i) = qddr.row(k);
      }
      out.cycle.push_back(r.cycle[static_cast<std::size_t>(s.begin + k)]);
    }
    q_parts.push_back(qk);
    qd_parts.push_back(qdk);
    qdd_parts.push_back(qddk);
    tau_parts.push_back(tauk);
    qr_parts.push_back(qrk);
    qdr_parts.push_back(qdrk);
    qddr_parts.push_back(qddrk);
    total += m;
  }
  const auto stack = [&](const std::vector<Eigen::MatrixXd>& parts) {
    Eigen::MatrixXd all(total, n);
    Eigen::Index at = 0;
    for (const auto& p : parts) {
      all.middleRows(at, p.rows()) = p;
      at += p.rows();
    }
    return all;
  };
  out.q = stack(q_parts);
  out.qd = stack(qd_parts);
  out.qdd = stack(qdd_parts);
  out.tau = stack(tau_parts);
  if (with_reference) {
    out.q_ref = stack(qr_parts);
    out.qd_ref = stack(qdr_parts);
    out.qdd_ref = stack(qddr_parts);
  }
  return out;
}

}  // namespace motion::ident
