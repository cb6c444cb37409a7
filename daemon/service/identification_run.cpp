#include "daemon/service/identification_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "control/identification/identify.hpp"
#include "control/identification/torque_validation.hpp"
#include "control/io/urdf_writer.hpp"
#include "control/trajectory/fourier_series.hpp"
#include "drivers/cia402/drive_state.hpp"

namespace motion::daemon {

using dds::IdentificationPhase;

namespace {

// The design: the study's series (5 harmonics, 0.8 of every limit), with fewer evaluations than
// the offline tool's default, so that the operator waits seconds, not a minute, before it moves.
constexpr int kHarmonics = 5;
constexpr double kMargin = 0.8;
constexpr int kIterations = 400;
constexpr int kInitialCandidates = 20;
constexpr int kCheckSamples = 4096;  // states per period where the series is checked against the limits

std::string number(double x, int digits = 4) {
  std::ostringstream out;
  out.precision(digits);
  out << x;
  return out.str();
}

/// The longest a rest-to-rest quintic over a joint's whole range can take within its v/a/j
/// limits (peak velocity 1.875 d/T, acceleration 5.77 d/T², jerk 60 d/T³): the move to the
/// series' start has ended by then.
double move_bound_s(const ident::ExcitationLimits& l, const control::JointLimits& m) {
  double t = 0.0;
  for (Eigen::Index i = 0; i < l.velocity_rad_s.size(); ++i) {
    const double d = l.position_max_rad[i] - l.position_min_rad[i];
    t = std::max({t, 1.875 * d / m.velocity[i], std::sqrt(5.7735 * d / m.acceleration[i]),
                  m.jerk[i] > 0.0 ? std::cbrt(60.0 * d / m.jerk[i]) : 0.0});
  }
  return t;
}

std::string cycles_text(const std::vector<std::uint64_t>& cycles) {
  std::string out;
  for (std::size_t k = 0; k < cycles.size() && k < 10; ++k) out += (k ? " " : "") + std::to_string(cycles[k]);
  if (cycles.size() > 10) out += " …";
  return out;
}

}  // namespace

IdentificationRun::IdentificationRun(Setup setup) : setup_(std::move(setup)) {
  if (!setup_.send) throw std::invalid_argument("identification: no command sink");
}

IdentificationRun::~IdentificationRun() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void IdentificationRun::fill(double duration_s, int& periods, double& period_s) {
  periods = std::max(1, static_cast<int>(std::ceil(duration_s / kLongestPeriodS - 1e-9)));
  period_s = duration_s / periods;
}

std::string IdentificationRun::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.phase == IdentificationPhase::kNone || status_.finished()) return {};
  return "identify refused: identification " + std::to_string(status_.request_id) + " is " +
         dds::identification_phase_name(status_.phase) + " (stop the group to end it)";
}

bool IdentificationRun::start(std::uint64_t request_id, double duration_s, const std::string& path) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (status_.phase != IdentificationPhase::kNone && !status_.finished()) return false;
  }
  if (worker_.joinable()) worker_.join();  // the last run's worker has finished: it set the phase last
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = dds::IdentificationStatus{};
  status_.request_id = request_id;
  status_.path = path;
  duration_s_ = duration_s;
  sent_ = started_ = false;
  samples_since_send_ = 0;
  rows_.clear();
  set_phase(IdentificationPhase::kDesigning);
  worker_ = std::thread([this] { work(); });
  return true;
}

void IdentificationRun::set_phase(IdentificationPhase phase) {
  status_.phase = phase;
  ++changes_;
  wake_.notify_all();
}

void IdentificationRun::fail(const std::string& why) {
  if (status_.finished()) return;
  status_.message = why;
  set_phase(IdentificationPhase::kFailed);
  spdlog::warn("identification {}: failed: {}", status_.request_id, why);
}

dds::IdentificationStatus IdentificationRun::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

std::uint64_t IdentificationRun::changes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return changes_;
}

void IdentificationRun::on_sample(const CycleSample& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  const IdentificationPhase p = status_.phase;
  if (p != IdentificationPhase::kDesigning && p != IdentificationPhase::kExciting) return;
  // A stop, a disable or a fault ends the run: the cycle has dropped the series already.
  if (s.state != GroupState::kEnabled) {
    fail(std::string("the group left enabled (") + group_state_name(s.state) + ") in cycle " + std::to_string(s.cycle) +
         " while " + dds::identification_phase_name(p) + ": nothing written");
    return;
  }
  if (!sent_) return;
  ++samples_since_send_;
  if (s.source == MotionSource::kExcitation) {
    started_ = true;
    if (rows_.size() < rows_.capacity()) {  // preallocated: never grows here
      Row r;
      r.cycle = s.cycle;
      r.enabled = true;
      for (std::size_t i = 0; i < s.axis_count && i < rt::kMaxAxes; ++i) {
        r.q[i] = s.position_rad[i];
        r.tau[i] = s.torque_measured_nm[i];
        r.ref[i] = s.reference_rad[i];
        r.enabled = r.enabled && drivers::cia402::decode_state(s.statusword[i]) == drivers::cia402::DriveState::kOperationEnabled;
      }
      rows_.push_back(r);
    }
    status_.progress = expected_rows_ > 0 ? std::min(1.0, static_cast<double>(rows_.size()) / static_cast<double>(expected_rows_)) : 0.0;
    return;
  }
  if (started_) {
    set_phase(IdentificationPhase::kFitting);  // the series has ended: the worker fits
    return;
  }
  // Neither the move to the start nor the series: the cycle refused the command, or another
  // motion took the group first.
  if (s.source != MotionSource::kMove && samples_since_send_ > 50) {
    fail(std::string("the cycle did not start the excitation (the reference source is ") +
         (s.source == MotionSource::kHold ? "hold" : "another motion") + "): nothing written");
  } else if (samples_since_send_ > wait_limit_cycles_) {
    fail("the excitation did not start within " + std::to_string(wait_limit_cycles_) + " cycles: nothing written");
  }
}

void IdentificationRun::work() {
  if (!design_and_send()) return;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [this] { return quit_ || status_.phase != IdentificationPhase::kExciting; });
    if (quit_ && !status_.finished()) fail("motiond is shutting down: nothing written");
    if (status_.phase != IdentificationPhase::kFitting) return;
  }
  fit_and_write();
}

bool IdentificationRun::design_and_send() {
  const Eigen::Index n = setup_.nominal.dof();
  int periods = 1;
  double period_s = 0.0;
  fill(duration_s_, periods, period_s);
  ident::ExcitationDesign design;
  control::FourierSeries series;
  try {
    const ident::ParameterLayout layout(n, ident::JointTerms{});
    ident::ChainRegressor regressor(setup_.nominal, layout);
    const ident::BaseParameters base = ident::find_base_parameters(regressor);
    ident::ExcitationOptions eo;
    eo.period_s = period_s;
    eo.harmonics = kHarmonics;
    eo.margin = kMargin;
    eo.iterations = kIterations;
    eo.initial_candidates = kInitialCandidates;
    design = ident::design_excitation(regressor, base, setup_.limits, eo);
    series = design.excitation.series();
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    fail(std::string("the excitation design failed: ") + e.what());
    return false;
  }
  int joint = -1;
  const control::SeriesCheck check = control::check_series(series, setup_.limits.position_min_rad, setup_.limits.position_max_rad,
                                                           setup_.move_limits, kCheckSamples, joint);
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.finished()) return false;  // stopped while designing
  if (quit_) {
    fail("motiond is shutting down: nothing written");
    return false;
  }
  if (check != control::SeriesCheck::kOk) {
    fail("the designed excitation leaves the limits of axis " + std::to_string(joint + 1) + ": nothing moved");
    return false;
  }
  const double cycles = periods * period_s / setup_.cycle_period_s;
  expected_rows_ = static_cast<std::size_t>(std::llround(cycles));
  rows_.reserve(expected_rows_ + 16);  // the worker's allocation, before the first sample is kept
  wait_limit_cycles_ = static_cast<std::uint64_t>((move_bound_s(setup_.limits, setup_.move_limits) + 2.0) / setup_.cycle_period_s);
  GroupCommand c;
  c.type = GroupCommand::Type::kExcitation;
  c.sequence = status_.request_id;
  c.excitation = series;
  c.periods = static_cast<std::uint32_t>(periods);
  if (!setup_.send(c)) {
    fail("the cycle's command queue is full: nothing moved");
    return false;
  }
  sent_ = true;
  status_.condition_number = design.condition_number;  // the design's, until the fit's replaces it
  status_.message = std::to_string(periods) + (periods == 1 ? " period of " : " periods of ") + number(period_s) + " s, " +
                    std::to_string(kHarmonics) + " harmonics, design condition number " + number(design.condition_number);
  spdlog::info("identification {}: excitation {}", status_.request_id, status_.message);
  set_phase(IdentificationPhase::kExciting);
  return true;
}

void IdentificationRun::fit_and_write() {
  ident::Recording recording;
  std::string path;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    path = status_.path;
    const Eigen::Index n = setup_.nominal.dof();
    const auto rows = static_cast<Eigen::Index>(rows_.size());
    for (Eigen::Index j = 0; j < n; ++j) recording.joints.push_back(setup_.nominal.spec(j).name);
    recording.period_s = setup_.cycle_period_s;
    recording.torque_timing = ident::TorqueTiming::kMeasured;
    recording.position_rad.resize(rows, n);
    recording.torque_nm.resize(rows, n);
    recording.reference_rad.resize(rows, n);
    for (Eigen::Index k = 0; k < rows; ++k) {
      const Row& r = rows_[static_cast<std::size_t>(k)];
      recording.cycle.push_back(r.cycle);
      recording.enabled.push_back(r.enabled);
      for (Eigen::Index j = 0; j < n; ++j) {
        recording.position_rad(k, j) = r.q[static_cast<std::size_t>(j)];
        recording.torque_nm(k, j) = r.tau[static_cast<std::size_t>(j)];
        recording.reference_rad(k, j) = r.ref[static_cast<std::size_t>(j)];
      }
    }
  }
  try {
    const ident::Identification id = ident::identify(setup_.nominal, recording, ident::IdentifyOptions{});
    const std::vector<ident::JointFit> fits =
        ident::compare_torques(id.samples.tau, ident::predicted_torque(*id.model, id.samples, &id.offset_nm));
    std::string r2;
    for (const auto& f : fits) r2 += " " + number(f.r_squared, 6);
    std::string comment = "Identified by motiond (motionctl identify) from " + std::to_string(recording.rows()) +
                          " cycles of its excitation: the kinematics of the group's model, link inertias\n"
                          "     fitted (physically consistent), friction as <dynamics damping friction>. Regressor "
                          "condition number " + number(id.estimate.condition_number) + ".\n"
                          "     R^2 per joint, recorded torque against this model's (with the offsets):" + r2 + ".\n"
                          "     Constant torque offsets found (drive bias; not a model property) in N m:";
    for (Eigen::Index j = 0; j < id.offset_nm.size(); ++j) comment += " " + number(id.offset_nm[j]);
    if (!id.sample_report.nan_cycles.empty()) {
      comment += ".\n     Non-finite samples left out in " + std::to_string(id.sample_report.nan_cycles.size()) +
                 " cycles: " + cycles_text(id.sample_report.nan_cycles);
    }
    // Written beside the target and renamed over it: a reader never sees half a file, and a
    // failure leaves whatever was there.
    const std::string partial = path + ".partial";
    control::write_urdf(partial, *id.model, comment);
    std::filesystem::rename(partial, path);
    std::lock_guard<std::mutex> lock(mutex_);
    status_.condition_number = id.estimate.condition_number;
    status_.r_squared.clear();
    for (const auto& f : fits) status_.r_squared.push_back(f.r_squared);
    status_.message = "wrote " + path + " (" + std::to_string(id.base.size()) + " base parameters, fit " +
                      number(id.fit_seconds, 2) + " s)";
    if (!id.sample_report.nan_cycles.empty()) {
      status_.message += "; non-finite samples left out in " + std::to_string(id.sample_report.nan_cycles.size()) +
                         " cycles: " + cycles_text(id.sample_report.nan_cycles);
    }
    status_.progress = 1.0;
    spdlog::info("identification {}: {}", status_.request_id, status_.message);
    set_phase(IdentificationPhase::kDone);
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    fail(std::string("the fit refused the run: ") + e.what() + ": nothing written");
  }
}

}  // namespace motion::daemon
