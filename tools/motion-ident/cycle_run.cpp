#include "tools/motion-ident/cycle_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "control/models/chain_dynamics.hpp"
#include "control/plants/chain_plant.hpp"
#include "daemon/cycle/motion_cycle.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "drivers/sim/sim_bus.hpp"
#include "rt/clock.hpp"

namespace motion::ident_tool {

namespace {

using daemon::GroupCommand;
using daemon::GroupState;

constexpr double kSettleS = 0.3;
constexpr int kCheckSamples = 4096;  ///< states per period where the series is checked

control::JointFriction friction_of(const control::ChainModel& m) {
  control::JointFriction f;
  for (Eigen::Index i = 0; i < m.dof(); ++i) f.joint[i] = m.spec(i).friction;
  return f;
}

std::unique_ptr<drivers::Bus> make_bus(const MachineSetup& s, CycleRun& run) {
  const control::ChainModel& plant = *s.plant;
  drivers::SimBusParams p;
  p.name = "sim0";
  p.period_ns = s.period_ns;
  p.substeps = s.substeps;
  p.axis_count = static_cast<std::size_t>(plant.dof());
  FeedbackErrors errors;
  errors.seed = s.noise_seed;
  std::mt19937_64 rng(s.seed);
  for (std::size_t i = 0; i < p.axis_count; ++i) {
    drivers::SimAxisParams& a = p.axes[i];
    a.name = plant.spec(static_cast<Eigen::Index>(i)).name;
    a.rated_torque_nm = plant.spec(static_cast<Eigen::Index>(i)).effort_limit;
    // Noise-free means exact: an encoder whose count is far below double round-off at a radian.
    a.encoder_counts_per_rev = s.noise == Noise::kRealistic ? 131072.0 : std::ldexp(1.0, 50);
    if (s.noise == Noise::kRealistic) {
      errors.torque_noise_nm[i] = s.noise_fraction * a.rated_torque_nm;
      const double sign = std::uniform_int_distribution<int>(0, 1)(rng) == 0 ? -1.0 : 1.0;
      errors.torque_bias_nm[i] = sign * s.bias_fraction * a.rated_torque_nm;
    }
  }
  errors.delay_cycles = bus_delay_cycles(s.noise);
  run.torque_bias_nm = errors.torque_bias_nm;
  auto sim = std::make_unique<drivers::SimBus>(p, std::make_unique<control::ChainPlant>(plant, friction_of(plant)));
  return std::make_unique<SensedBus>(std::move(sim), errors);
}

std::unique_ptr<daemon::AxisGroup> make_group(const MachineSetup& s) {
  const control::ChainModel& model = *s.model;
  const Eigen::Index n = model.dof();
  daemon::GroupParams gp;
  gp.name = "arm";
  gp.dof = n;
  gp.period_ns = s.period_ns;
  for (Eigen::Index i = 0; i < n; ++i) {
    const control::ChainJointSpec& j = s.plant->spec(i);
    daemon::AxisLimits& l = gp.limits[i];
    if (j.position_lower < j.position_upper) {
      l.position_min_rad = j.position_lower;
      l.position_max_rad = j.position_upper;
    }
    l.velocity_rad_s = j.velocity_limit;
    l.acceleration_rad_s2 = s.acceleration_limit_rad_s2[i];
    // The series bounds position, velocity and acceleration; the quintic move to its start is
    // bounded by its duration, so jerk is not what bounds either here.
    l.jerk_rad_s3 = 1e5;
    l.torque_nm = j.effort_limit;
    l.following_error_rad = std::max(s.following_error_limit_rad, s.following_error_rad[static_cast<std::size_t>(i)]);
    l.velocity_fault_rad_s = 1.5 * j.velocity_limit;
  }
  daemon::LawBundle law;
  law.model = std::make_unique<control::ChainDynamics>(model);
  control::CtcConfig cfg;
  cfg.torque_limit_nm.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    cfg.axis[i] = s.gains;
    cfg.torque_limit_nm[i] = s.plant->spec(i).effort_limit;
  }
  cfg.integral = s.ctc_integral;
  cfg.friction.enabled = true;
  cfg.friction.friction = friction_of(model);
  law.law = std::make_unique<control::ComputedTorqueController>(*law.model, cfg);
  return std::make_unique<daemon::AxisGroup>(gp, std::move(law));
}

/// Plays the identification program on the cycle: enable, then the excitation command.
class ExcitationTask final : public rt::CycleTask {
 public:
  ExcitationTask(daemon::MotionCycle& cycle, const control::FourierSeries& series, int periods, double move_s, CycleRun& run)
      : cycle_(cycle), run_(run), n_(series.dof) {
    excitation_.type = GroupCommand::Type::kExcitation;
    excitation_.excitation = series;
    excitation_.periods = static_cast<std::uint32_t>(periods);
    excitation_.duration_s = move_s;
  }

  bool run_cycle(const rt::CycleTiming& t, rt::PhaseTimes& phases) noexcept override {
    if (t.cycle == 1) push(GroupCommand::Type::kEnable);
    const bool more = cycle_.run_cycle(t, phases);
    daemon::CycleSample s;
    while (cycle_.samples().try_pop(s)) record(s);
    rt::Event ev;
    while (cycle_.events().pop(ev)) on_event(ev);
    // From rest on the reference: after the ramp that starts tracking, as a trajectory waits.
    if (stage_ == Stage::kEnabling && last_state_ == GroupState::kEnabled && last_source_ == daemon::MotionSource::kHold) {
      push_command(excitation_);
      stage_ = Stage::kExciting;
    }
    if (stage_ == Stage::kDone && t.t_k >= done_at_) return false;
    if (last_state_ == GroupState::kFault || !failure.empty()) return false;
    return more;
  }

  std::string failure;

  std::vector<double> rms_error() const {
    std::vector<double> out;
    for (Eigen::Index i = 0; i < n_; ++i) {
      out.push_back(series_cycles_ > 0 ? std::sqrt(error_sq_[static_cast<std::size_t>(i)] / static_cast<double>(series_cycles_)) : 0.0);
    }
    return out;
  }
  double max_error() const noexcept { return max_error_; }

 private:
  enum class Stage : std::uint8_t { kEnabling, kExciting, kDone };

  void push(GroupCommand::Type type) {
    GroupCommand c;
    c.type = type;
    push_command(c);
  }
  void push_command(const GroupCommand& c) {
    GroupCommand copy = c;
    copy.sequence = ++sequence_;
    if (!cycle_.commands().try_push(copy)) failure = "command ring full";
  }

  void record(const daemon::CycleSample& s) {
    last_state_ = s.state;
    last_source_ = s.source;
    RecordedCycle r;
    r.cycle = s.cycle;
    r.t_k = s.t_k;
    const drivers::ProcessImage& image = cycle_.image(0);
    const bool series = s.source == daemon::MotionSource::kExcitation;
    for (Eigen::Index i = 0; i < n_; ++i) {
      const auto a = static_cast<std::size_t>(i);
      r.q[a] = s.position_rad[a];
      r.qd[a] = s.velocity_rad_s[a];
      r.tau[a] = s.torque_nm[a];
      r.ref[a] = s.reference_rad[a];
      r.ferr[a] = s.following_error_rad[a];
      r.tau_measured[a] = image.feedback[a].torque_nm;
      r.drive_state[a] = static_cast<std::uint8_t>(drivers::cia402::decode_state(s.statusword[a]));
      if (series) error_sq_[a] += s.following_error_rad[a] * s.following_error_rad[a];
      if (s.state == GroupState::kEnabled) max_error_ = std::max(max_error_, std::abs(s.following_error_rad[a]));
    }
    if (series) ++series_cycles_;
    run_.cycles.push_back(r);
  }

  void on_event(const rt::Event& ev) {
    if (ev.severity == rt::Severity::kFault && failure.empty()) {
      char text[160];
      std::snprintf(text, sizeof text, "the group faulted in cycle %llu: %s on axis %d (value %.4g, limit %.4g)",
                    static_cast<unsigned long long>(ev.cycle), rt::event_name(ev.code), ev.axis, ev.value, ev.limit);
      failure = text;
    }
    if (ev.code == rt::EventCode::kCommandRejected && failure.empty()) {
      failure = "the group refused command " + std::to_string(static_cast<long long>(ev.value)) + " (reason " +
                std::to_string(ev.limit) + ")";
    }
    if (ev.code == rt::EventCode::kMotionDone && stage_ == Stage::kExciting) {
      stage_ = Stage::kDone;
      done_at_ = ev.t_k + rt::from_seconds(kSettleS);
    }
  }

  daemon::MotionCycle& cycle_;
  CycleRun& run_;
  Eigen::Index n_;
  GroupCommand excitation_;
  Stage stage_ = Stage::kEnabling;
  GroupState last_state_ = GroupState::kDisabled;
  daemon::MotionSource last_source_ = daemon::MotionSource::kHold;
  rt::Nanos done_at_ = 0;
  std::uint64_t sequence_ = 0;
  std::array<double, drivers::kMaxAxes> error_sq_{};
  std::uint64_t series_cycles_ = 0;
  double max_error_ = 0.0;
};

}  // namespace

CycleRun run_on_cycle(const MachineSetup& s, const ident::FourierExcitation& e, int periods) {
  if (s.plant == nullptr || s.model == nullptr) throw std::invalid_argument("cycle run: plant and model needed");
  if (periods < 1) throw std::invalid_argument("cycle run: at least one period");
  CycleRun run;
  std::vector<std::unique_ptr<drivers::Bus>> buses;
  buses.push_back(make_bus(s, run));
  std::vector<std::unique_ptr<daemon::AxisGroup>> groups;
  groups.push_back(make_group(s));
  daemon::MotionCycle cycle(std::move(buses), std::move(groups));
  for (Eigen::Index i = 0; i < e.dof(); ++i) {
    auto& image = cycle.image(0);
    cycle.group(0).bind(static_cast<std::size_t>(i), &image.feedback[static_cast<std::size_t>(i)], &image.command[static_cast<std::size_t>(i)]);
  }
  // Check the series against the group's limits, as the command server checks a command, for
  // a clear error before anything moves.
  const control::FourierSeries series = e.series();
  {
    const daemon::GroupParams& gp = cycle.group(0).params();
    control::JointVector q_min(e.dof()), q_max(e.dof());
    control::JointLimits limits;
    limits.velocity.resize(e.dof());
    limits.acceleration.resize(e.dof());
    limits.jerk.resize(e.dof());
    for (Eigen::Index i = 0; i < e.dof(); ++i) {
      const daemon::AxisLimits& l = gp.limits[static_cast<std::size_t>(i)];
      q_min[i] = l.position_min_rad;
      q_max[i] = l.position_max_rad;
      limits.velocity[i] = l.velocity_rad_s;
      limits.acceleration[i] = l.acceleration_rad_s2;
      limits.jerk[i] = l.jerk_rad_s3;
    }
    int joint = -1;
    const control::SeriesCheck check = control::check_series(series, q_min, q_max, limits, kCheckSamples, joint);
    if (check != control::SeriesCheck::kOk) {
      throw std::runtime_error("the excitation leaves the axes' limits (check " + std::to_string(static_cast<int>(check)) +
                               ", joint " + std::to_string(joint + 1) + "): lower --margin");
    }
  }
  ExcitationTask task(cycle, series, periods, s.move_to_start_s, run);
  cycle.activate();
  const std::uint64_t period_cycles = static_cast<std::uint64_t>(rt::from_seconds(e.period_s) / s.period_ns);
  run.cycles.reserve(static_cast<std::size_t>(period_cycles) * static_cast<std::size_t>(periods) + 10000);
  rt::SimClock clock;
  rt::LoopConfig loop;
  loop.period_ns = s.period_ns;
  loop.overrun_limit = 0;  // simulated time: the host's speed is not the machine's
  rt::CycleLoop cycle_loop(clock, loop, task);
  cycle_loop.run();
  cycle.deactivate();
  if (!task.failure.empty()) throw std::runtime_error(task.failure);
  run.rms_error_rad = task.rms_error();
  run.max_error_rad = task.max_error();
  run.seconds = run.cycles.empty() ? 0.0 : rt::to_seconds(run.cycles.back().t_k - run.cycles.front().t_k);
  return run;
}

}  // namespace motion::ident_tool
