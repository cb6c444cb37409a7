#include "tools/motion-ident/commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "control/identification/excitation_design.hpp"
#include "control/identification/identification_error.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/io/urdf_writer.hpp"
#include "control/models/chain_match.hpp"
#include "tools/motion-ident/record_csv.hpp"
#include "tools/motion-ident/report.hpp"

namespace motion::ident_tool {

namespace {

// The study's bounds, as the identification's requirements state them.
constexpr double kRigidBodyBoundNoiseFree = 0.005;  // identified vs true rigid-body torque, RMS
constexpr double kRigidBodyBoundRealistic = 0.03;
constexpr double kFrictionBound = 0.05;             // each Coulomb and viscous coefficient
// "Nearly as well": computed torque on the identified model within 20 % of the true model's
// tracking error, and the nominal model (the one the controller had) visibly worse.
constexpr double kTrackingRatioBound = 1.2;
// The friction the excitation runs' law allows for, unmodelled, as a fraction of the rated torque.
constexpr double kFrictionFraction = 0.05;
// --periods-auto runs at most this many (40 minutes at the default 10 s).
constexpr int kMostPeriods = 300;

/// The periods that bring a spread of `spread` after `periods` to half of `bound`.
int periods_for(int periods, double spread, double bound) {
  return static_cast<int>(std::ceil(periods * std::pow(2.0 * spread / bound, 2)));
}

ident::JointTerms joint_terms(const CommonOptions& c) {
  ident::JointTerms t;
  t.armature = c.armature;
  t.stribeck = c.stribeck_velocity_rad_s > 0.0;
  if (t.stribeck) t.stribeck_velocity_rad_s = c.stribeck_velocity_rad_s;
  return t;
}

ident::IdentifyOptions identify_options(const CommonOptions& c) {
  ident::IdentifyOptions o;
  o.terms = joint_terms(c);
  o.samples.cutoff_hz = c.cutoff_hz;
  o.samples.decimation = c.decimation;
  o.fit.max_condition = c.max_condition;
  return o;
}

std::vector<std::string> joint_names(const control::ChainModel& m) {
  std::vector<std::string> names;
  for (Eigen::Index i = 0; i < m.dof(); ++i) names.push_back(m.spec(i).name);
  return names;
}

std::string sibling(const std::string& path, const std::string& suffix) {
  std::filesystem::path p(path);
  p.replace_extension();
  return p.string() + suffix;
}

void print_samples(const ident::Identification& id) {
  const ident::SampleReport& r = id.sample_report;
  std::printf("samples: %lld states from %zu runs of usable cycles (%zu too short, %zu rows disabled), zero-phase "
              "low-pass at %.4g Hz\n",
              static_cast<long long>(id.samples.rows()), r.segments, r.short_segments, r.disabled_rows, r.cutoff_hz);
  if (!r.nan_cycles.empty()) {
    std::printf("non-finite samples in %zu cycles, left out:", r.nan_cycles.size());
    for (std::size_t k = 0; k < r.nan_cycles.size() && k < 20; ++k) std::printf(" %llu", static_cast<unsigned long long>(r.nan_cycles[k]));
    std::printf("%s\n", r.nan_cycles.size() > 20 ? " …" : "");
  }
  std::printf("base parameters: %lld of %lld; regressor condition number (columns scaled) %.4g; fit %.3f s; "
              "consistent model %.3g σ from the estimate after %d iterations\n",
              static_cast<long long>(id.base.size()), static_cast<long long>(id.layout.size()), id.estimate.condition_number,
              id.fit_seconds, id.consistent.mahalanobis, id.consistent.iterations);
}

void write_model(const std::string& path, const ident::Identification& id, const std::string& from) {
  std::string comment = "Identified by motion-ident from " + from + ": the kinematics of the nominal model, link inertias\n"
                        "     fitted (physically consistent), friction as <dynamics damping friction>. Constant torque offsets\n"
                        "     found (drive bias; not a model property) in N m:";
  char text[32];
  for (Eigen::Index j = 0; j < id.offset_nm.size(); ++j) {
    std::snprintf(text, sizeof text, " %.4g", id.offset_nm[j]);
    comment += text;
  }
  control::write_urdf(path, *id.model, comment);
}

ident::ExcitationLimits excitation_limits(const control::ChainModel& m, const SimulateOptions& o) {
  const Eigen::Index n = m.dof();
  ident::ExcitationLimits l;
  l.position_min_rad.resize(n);
  l.position_max_rad.resize(n);
  l.velocity_rad_s.resize(n);
  l.acceleration_rad_s2 = control::JointVector::Constant(n, o.acceleration_limit_rad_s2);
  if (!o.bounds_rad.empty() && static_cast<Eigen::Index>(o.bounds_rad.size()) != 2 * n) {
    throw std::invalid_argument("--bounds needs a low and a high value for each of the " + std::to_string(n) + " joints");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const control::ChainJointSpec& s = m.spec(i);
    if (!o.bounds_rad.empty()) {
      l.position_min_rad[i] = o.bounds_rad[static_cast<std::size_t>(2 * i)];
      l.position_max_rad[i] = o.bounds_rad[static_cast<std::size_t>(2 * i + 1)];
    } else if (s.position_lower < s.position_upper) {
      l.position_min_rad[i] = s.position_lower;
      l.position_max_rad[i] = s.position_upper;
    } else {
      throw std::invalid_argument("joint '" + s.name + "' has no position range: give --bounds");
    }
    if (s.position_lower < s.position_upper &&
        (l.position_min_rad[i] < s.position_lower || l.position_max_rad[i] > s.position_upper)) {
      throw std::invalid_argument("--bounds of joint '" + s.name + "' exceed its limits");
    }
    if (!(s.velocity_limit > 0.0)) throw std::invalid_argument("joint '" + s.name + "' has no velocity limit");
    l.velocity_rad_s[i] = s.velocity_limit;
  }
  return l;
}

ident::Recording recorded(const CycleRun& run, const std::vector<std::string>& names, const std::string& csv) {
  write_recording_csv(csv, names, run.cycles);
  return read_recording_csv(csv, names);
}

double rms_of(const std::vector<double>& v) {
  double ss = 0.0;
  for (double x : v) ss += x * x;
  return std::sqrt(ss / static_cast<double>(std::max<std::size_t>(v.size(), 1)));
}

/// Per joint √mean((a − b)²) / √mean(b²).
std::vector<double> relative_rms(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  std::vector<double> out;
  for (Eigen::Index j = 0; j < a.cols(); ++j) out.push_back((a.col(j) - b.col(j)).norm() / b.col(j).norm());
  return out;
}

}  // namespace

int run_simulate(const SimulateOptions& o) {
  const control::ChainModel nominal = control::load_urdf(o.common.robot);
  const control::ChainModel plant = control::load_urdf(o.plant);
  control::require_same_joints(plant, o.plant, nominal, o.common.robot);
  const std::vector<std::string> names = joint_names(nominal);
  const Eigen::Index n = nominal.dof();

  // The excitation, designed on the nominal kinematics (the base parameters depend on nothing else).
  const ident::ParameterLayout layout(n, joint_terms(o.common));
  ident::ChainRegressor regressor(nominal, layout);
  const ident::BaseParameters base = ident::find_base_parameters(regressor);
  const ident::ExcitationLimits limits = excitation_limits(nominal, o);
  ident::ExcitationOptions eo;
  eo.period_s = o.period_s;
  eo.harmonics = o.harmonics;
  eo.margin = o.margin;
  eo.iterations = o.iterations;
  eo.seed = o.seed;
  const ident::ExcitationDesign design = ident::design_excitation(regressor, base, limits, eo);
  std::printf("excitation: %d harmonics of %.3g s, %d periods; condition number of its base regressor %.4g (%d candidates)\n",
              o.harmonics, o.period_s, o.periods, design.condition_number, design.evaluations);

  MachineSetup setup;
  setup.plant = &plant;
  setup.model = &nominal;
  setup.noise = o.noise;
  setup.seed = o.seed;
  setup.noise_seed = o.seed;
  setup.acceleration_limit_rad_s2 = limits.acceleration_rad_s2;
  // The excitation runs' law: computed torque with an integral, on the nominal model carrying
  // the payload bound. The law's inertia M̂ is then at most r times the true arm's, r from the
  // lightest arm the run may meet (the least payload), and never below it (the truth's links
  // only add mass): the loop stays stable (r ≥ 1 > 1/9) and its fastest pole, 3 r ωn, is what
  // the feedback's delay bounds. The integral takes the payload's gravity the bound gets wrong.
  const control::ChainModel law_model = with_payload(nominal, o.payload);
  const control::ChainModel lightest_arm = with_payload(nominal, lightest(o.payload));
  setup.ctc_integral = true;
  setup.model = &law_model;
  // The group's velocity estimate (GroupParams' default), and the phase the delay may take from
  // the fastest mode (about 17°).
  constexpr double kVelocityFilterHz = 150.0;
  constexpr double kDelayPhaseRad = 0.3;
  const auto size_law = [&](const ident::FourierExcitation& e, MachineSetup& s, bool report) {
    const control::JointVector rest = control::JointVector::Zero(n);
    const double ratio = inertia_ratio_bound(law_model, lightest_arm, e, rest);
    const double period_s = static_cast<double>(s.period_ns) * 1e-9;
    const double delay_s = (bus_delay_cycles(o.noise) + 0.5) * period_s + 1.0 / (2.0 * M_PI * kVelocityFilterHz);
    const double wn_max = delay_limited_natural_frequency(ratio, delay_s, kDelayPhaseRad);
    const double wn = std::min(o.tracking_natural_frequency_rad_s, wn_max);
    s.gains = control::CtcAxisGains{wn, 1.0};
    // The following-error limit each joint needs: the peak error of a step of the whole
    // unmodelled torque bound (the payload's gravity between bound and least, friction) on the
    // lightest arm's smallest inertia, never below the group's own limit.
    const InertiaRange inertia = inertia_range(nominal, e, rest, lightest(o.payload));
    PayloadBound span = o.payload;
    span.mass_kg = o.payload.mass_kg - o.payload.min_mass_kg;
    const control::JointVector d = unmodelled_torque_bound(nominal, e, rest, span, kFrictionFraction);
    for (Eigen::Index j = 0; j < n; ++j) {
      s.following_error_rad[static_cast<std::size_t>(j)] = step_error_peak_rad(d[j], inertia.low[j], wn);
    }
    if (!report) return;
    std::printf("excitation runs' law: computed torque with integral on the nominal model with a %.3g kg payload (radius %.3g m, "
                "%.3g m out), poles at -%.3g rad/s (triple); its inertia up to %.3g times the lightest arm's (a %.3g kg payload); "
                "the feedback's %.3g ms delay allows wn <= %.3g rad/s at %.2g rad of phase\n",
                o.payload.mass_kg, o.payload.radius_m, o.payload.offset_m, wn, ratio, o.payload.min_mass_kg, 1e3 * delay_s, wn_max,
                kDelayPhaseRad);
    std::printf("%-22s %10s %10s %10s %12s\n", "joint", "J kg m2", "max/J", "d N m", "FE lim mrad");
    for (Eigen::Index j = 0; j < n; ++j) {
      std::printf("%-22s %10.4g %10.3g %10.4g %12.4g\n", names[static_cast<std::size_t>(j)].c_str(), inertia.low[j],
                  inertia.high[j] / inertia.low[j], d[j],
                  1e3 * std::max(s.following_error_limit_rad, s.following_error_rad[static_cast<std::size_t>(j)]));
    }
  };
  size_law(design.excitation, setup, true);
  const std::string csv = o.record_out.empty() ? sibling(o.common.out, "_excitation.csv") : o.record_out;
  const double rigid_bound = o.noise == Noise::kNone ? kRigidBodyBoundNoiseFree : kRigidBodyBoundRealistic;
  const auto excite_and_fit = [&](int periods, CycleRun& run) {
    run = run_on_cycle(setup, design.excitation, periods);
    const ident::Recording recording = recorded(run, names, csv);
    std::printf("recorded %zu cycles (%.1f s simulated, %d periods) to %s; tracked with RMS error %.3g mrad over the series, "
                "largest following error %.3g mrad (limit %.3g mrad)\n",
                run.cycles.size(), run.seconds, periods, csv.c_str(), 1e3 * rms_of(run.rms_error_rad), 1e3 * run.max_error_rad,
                1e3 * setup.following_error_limit_rad);
    ident::Identification fitted = ident::identify(nominal, recording, identify_options(o.common));
    print_samples(fitted);
    return fitted;
  };
  CycleRun run;
  ident::Identification id = excite_and_fit(o.periods, run);
  if (o.periods_auto) {
    // The run's own covariance says how long a noise-limited estimate must be: its spread falls
    // as 1/√(periods), and the rule is two σ of every joint's rigid-body torque within the bound
    // (levels from the fitted model itself: no truth is needed for this).
    const std::vector<double> spread = predicted_rigid_error(id, nominal, id.samples, ident::rigid_body_torque(*id.model, id.samples));
    const double worst = *std::max_element(spread.begin(), spread.end());
    const int needed = periods_for(o.periods, worst, rigid_bound);
    std::printf("the noise leaves up to %.3g %% (1σ) of a joint's rigid-body torque after %d periods: %d periods for two σ within "
                "%.3g %%%s\n",
                100.0 * worst, o.periods, needed, 100.0 * rigid_bound, needed > o.periods ? "; running them" : "");
    if (needed > o.periods) id = excite_and_fit(std::min(needed, kMostPeriods), run);
  }
  write_model(o.common.out, id, csv);
  const control::ChainModel identified = control::load_urdf(o.common.out);
  control::JointVector true_offset(n);
  for (Eigen::Index j = 0; j < n; ++j) true_offset[j] = run.torque_bias_nm[static_cast<std::size_t>(j)];
  std::printf("\nidentification (truth %s, nominal %s):\n%s\n%s\n", o.plant.c_str(), o.common.robot.c_str(),
              base_parameter_table(id, nominal, &plant, &true_offset).c_str(),
              joint_term_table(id, nominal, &plant, &true_offset).c_str());

  // Validation on a second excitation (another seed and period), through the cycle again.
  ident::ExcitationOptions vo = eo;
  vo.seed = o.seed + 1000;
  vo.period_s = 0.7 * o.period_s;
  vo.iterations = std::max(100, o.iterations / 5);
  const ident::ExcitationDesign validation = ident::design_excitation(regressor, base, limits, vo);
  MachineSetup vsetup = setup;
  vsetup.noise_seed = o.seed + 1000;
  size_law(validation.excitation, vsetup, false);
  const CycleRun vrun = run_on_cycle(vsetup, validation.excitation, 1);
  const std::string vcsv = sibling(csv, "_validation.csv");
  ident::SampleReport vreport;
  const ident::IdentificationSamples vs = ident::prepare_samples(recorded(vrun, names, vcsv), identify_options(o.common).samples, vreport);
  const std::vector<ident::JointFit> fits = ident::compare_torques(vs.tau, ident::predicted_torque(identified, vs, &id.offset_nm));
  std::printf("validation on %s (%.3g s, condition number %.4g): measured against predicted by %s\n%s\n", vcsv.c_str(),
              vo.period_s, validation.condition_number, o.common.out.c_str(), torque_fit_table(fits, identified).c_str());

  // The study: the identified model against the truth.
  const Eigen::MatrixXd rb_true = ident::rigid_body_torque(plant, vs);
  const std::vector<double> rb_id = relative_rms(ident::rigid_body_torque(identified, vs), rb_true);
  const std::vector<double> rb_nom = relative_rms(ident::rigid_body_torque(nominal, vs), rb_true);
  const std::vector<double> rb_noise = predicted_rigid_error(id, nominal, vs, rb_true);
  bool pass = true;
  std::printf("rigid-body torque on the validation states, RMS error relative to the truth's (bound %.3g %%), and the 1σ the\n"
              "estimate's covariance predicts from the noise alone:\n", 100.0 * rigid_bound);
  std::printf("%-22s %10s %10s %10s   %10s %10s\n", "joint", "identified", "predicted", "nominal", "coulomb", "viscous");
  for (Eigen::Index j = 0; j < n; ++j) {
    const control::FrictionParams& ft = plant.spec(j).friction;
    const control::FrictionParams& fi = identified.spec(j).friction;
    const double ec = ft.coulomb_nm > 0.0 ? std::abs(fi.coulomb_nm - ft.coulomb_nm) / ft.coulomb_nm : 0.0;
    const double ev = ft.viscous_nm_s > 0.0 ? std::abs(fi.viscous_nm_s - ft.viscous_nm_s) / ft.viscous_nm_s : 0.0;
    std::printf("%-22s %9.3f%% %9.3f%% %9.3f%%   %9.3f%% %9.3f%%\n", names[static_cast<std::size_t>(j)].c_str(),
                100.0 * rb_id[static_cast<std::size_t>(j)], 100.0 * rb_noise[static_cast<std::size_t>(j)],
                100.0 * rb_nom[static_cast<std::size_t>(j)], 100.0 * ec, 100.0 * ev);
    pass = pass && rb_id[static_cast<std::size_t>(j)] <= rigid_bound && ec <= kFrictionBound && ev <= kFrictionBound;
  }

  // Computed torque on the validation trajectory with three models of the same plant; a model
  // too wrong for it stops the group (a fault), which counts as the worst tracking.
  const control::ChainModel* models[] = {&plant, &identified, &nominal};
  const char* labels[] = {"true", "identified", "nominal"};
  double tracking[3];
  std::string faults[3];
  for (int m = 0; m < 3; ++m) {
    MachineSetup s = vsetup;
    s.ctc_integral = false;
    s.gains = MachineSetup{}.gains;  // the comparison's own poles, not the excitation's
    s.model = models[m];
    try {
      tracking[m] = rms_of(run_on_cycle(s, validation.excitation, 1).rms_error_rad);
    } catch (const std::runtime_error& e) {
      tracking[m] = std::numeric_limits<double>::infinity();
      faults[m] = e.what();
    }
  }
  std::printf("\ncomputed torque (wn %.3g rad/s, zeta %.3g) on the validation trajectory, RMS tracking error over the joints:\n",
              MachineSetup{}.gains.natural_frequency_rad_s, MachineSetup{}.gains.damping_ratio);
  for (int m = 0; m < 3; ++m) {
    if (faults[m].empty()) {
      std::printf("  %-10s model: %8.4f mrad  (ratio to the true model %.3f)\n", labels[m], 1e3 * tracking[m], tracking[m] / tracking[0]);
    } else {
      std::printf("  %-10s model: stopped: %s\n", labels[m], faults[m].c_str());
    }
  }
  const double ratio = tracking[1] / tracking[0];
  pass = pass && faults[0].empty() && faults[1].empty() && ratio <= kTrackingRatioBound && tracking[2] > tracking[1];
  std::printf("identified/true tracking-error ratio %.3f (bound %.2f); nominal/true %.3f\n", ratio, kTrackingRatioBound,
              tracking[2] / tracking[0]);
  std::printf("\nregrouping of the base parameters:\n%s", base.regrouping(layout).c_str());
  if (o.check) std::printf("study check: %s\n", pass ? "pass" : "FAIL");
  return o.check && !pass ? 1 : 0;
}

int run_fit(const FitCommandOptions& o) {
  const control::ChainModel nominal = control::load_urdf(o.common.robot);
  std::vector<std::string> axes = o.axes.empty() ? joint_names(nominal) : o.axes;
  if (static_cast<Eigen::Index>(axes.size()) != nominal.dof()) {
    throw ident::IdentificationError("--axes names " + std::to_string(axes.size()) + " axes, the robot has " +
                                     std::to_string(nominal.dof()) + " joints");
  }
  ident::Recording recording = read_recording_csv(o.record, axes);
  recording.joints = joint_names(nominal);  // the axes stand for the robot's joints, in order
  const ident::IdentifyOptions options = identify_options(o.common);
  const ident::Identification id = ident::identify(nominal, recording, options);
  print_samples(id);
  write_model(o.common.out, id, o.record);
  const control::ChainModel identified = control::load_urdf(o.common.out);
  std::printf("\nidentification (nominal %s):\n%s\n%s\n", o.common.robot.c_str(),
              base_parameter_table(id, nominal, nullptr, nullptr).c_str(), joint_term_table(id, nominal, nullptr, nullptr).c_str());
  std::printf("wrote %s\n", o.common.out.c_str());
  if (!o.validate.empty()) {
    ident::Recording v = read_recording_csv(o.validate, axes);
    ident::SampleReport report;
    const ident::IdentificationSamples vs = ident::prepare_samples(v, options.samples, report);
    if (vs.rows() == 0) throw ident::IdentificationError(o.validate + ": no usable samples");
    const std::vector<ident::JointFit> fits = ident::compare_torques(vs.tau, ident::predicted_torque(identified, vs, &id.offset_nm));
    std::printf("validation on %s: measured against predicted\n%s", o.validate.c_str(), torque_fit_table(fits, identified).c_str());
  }
  return 0;
}

}  // namespace motion::ident_tool
