#include "tools/motion-ident/cycle_run.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "control/models/chain_dynamics.hpp"
#include "control/plants/chain_plant.hpp"
#include "daemon/motion_cycle.hpp"
#include "daemon/trajectory_command.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "drivers/sim/sim_bus.hpp"
#include "rt/clock.hpp"

namespace motion::ident_tool {

namespace {

using daemon::GroupCommand;
using daemon::GroupState;

constexpr int kWaypointsPerPeriod = static_cast<int>(GroupCommand::kMaxWaypoints);
constexpr double kMoveToStartS = 2.0;
constexpr double kSettleS = 0.3;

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
  errors.delay_cycles = s.noise == Noise::kRealistic ? 1 : 0;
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
  for (Eigen::Index i = 0; i < n; ++i) {
    const control::ChainJointSpec& j = s.plant->spec(i);
    daemon::AxisLimits& l = gp.limits[i];
    if (j.position_lower < j.position_upper) {
      l.position_min_rad = j.position_lower;
      l.position_max_rad = j.position_upper;
    }
    l.velocity_rad_s = j.velocity_limit;
    l.acceleration_rad_s2 = s.acceleration_limit_rad_s2[i];
    // The excitation bounds position, velocity and acceleration; a path through its waypoints
    // has jerk peaks no limit of the excitation speaks of, so jerk is not what bounds it here.
    l.jerk_rad_s3 = 1e5;
    l.torque_nm = j.effort_limit;
    l.following_error_rad = s.following_error_limit_rad;
    l.velocity_fault_rad_s = 1.5 * j.velocity_limit;
  }
  control::CtcConfig cfg;
  cfg.torque_limit_nm.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    cfg.axis[i] = s.gains;
    cfg.torque_limit_nm[i] = s.plant->spec(i).effort_limit;
  }
  cfg.friction.enabled = true;
  cfg.friction.friction = friction_of(model);
  daemon::LawBundle law;
  law.model = std::make_unique<control::ChainDynamics>(model);
  law.law = std::make_unique<control::ComputedTorqueController>(*law.model, cfg);
  return std::make_unique<daemon::AxisGroup>(gp, std::move(law));
}

/// Plays the identification program on the cycle: enable, move to the start, the periods.
class ExcitationTask final : public rt::CycleTask {
 public:
  ExcitationTask(daemon::MotionCycle& cycle, const ident::FourierExcitation& e, int periods, CycleRun& run)
      : cycle_(cycle), e_(e), periods_(periods), run_(run), n_(e.dof()) {
    control::JointVector q, qd, qdd;
    e_.sample(0.0, q, qd, qdd);
    move_.type = GroupCommand::Type::kMove;
    move_.duration_s = kMoveToStartS;
    for (Eigen::Index i = 0; i < n_; ++i) move_.target_rad[static_cast<std::size_t>(i)] = q[i];
    period_.type = GroupCommand::Type::kTrajectory;
    period_.waypoint_count = static_cast<std::uint8_t>(kWaypointsPerPeriod);
    for (int w = 0; w < kWaypointsPerPeriod; ++w) {
      const double t = e_.period_s * (w + 1) / kWaypointsPerPeriod;
      e_.sample(t, q, qd, qdd);
      period_.waypoint_time_s[static_cast<std::size_t>(w)] = t;
      for (Eigen::Index i = 0; i < n_; ++i) period_.waypoint_rad[static_cast<std::size_t>(w)][static_cast<std::size_t>(i)] = q[i];
    }
  }

  const GroupCommand& period_command() const noexcept { return period_; }

  bool run_cycle(const rt::CycleTiming& t, rt::PhaseTimes& phases) noexcept override {
    if (t.cycle == 1) push(GroupCommand::Type::kEnable);
    const bool more = cycle_.run_cycle(t, phases);
    daemon::CycleSample s;
    while (cycle_.samples().try_pop(s)) record(s);
    rt::Event ev;
    while (cycle_.events().pop(ev)) on_event(ev);
    if (stage_ == Stage::kEnabling && last_state_ == GroupState::kEnabled) {
      push_command(move_);
      stage_ = Stage::kMoving;
    }
    if (stage_ == Stage::kDone && t.t_k >= done_at_) return false;
    if (last_state_ == GroupState::kFault || !failure.empty()) return false;
    return more;
  }

  std::string failure;

 private:
  enum class Stage : std::uint8_t { kEnabling, kMoving, kExciting, kDone };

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
    RecordedCycle r;
    r.cycle = s.cycle;
    r.t_k = s.t_k;
    const drivers::ProcessImage& image = cycle_.image(0);
    for (Eigen::Index i = 0; i < n_; ++i) {
      const auto a = static_cast<std::size_t>(i);
      r.q[a] = s.position_rad[a];
      r.qd[a] = s.velocity_rad_s[a];
      r.tau[a] = s.torque_nm[a];
      r.ref[a] = s.reference_rad[a];
      r.ferr[a] = s.following_error_rad[a];
      r.tau_measured[a] = image.feedback[a].torque_nm;
      r.drive_state[a] = static_cast<std::uint8_t>(drivers::cia402::decode_state(s.statusword[a]));
      if (stage_ == Stage::kExciting) {
        error_sq_[a] += s.following_error_rad[a] * s.following_error_rad[a];
      }
    }
    if (stage_ == Stage::kExciting) ++exciting_cycles_;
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
    if (ev.code != rt::EventCode::kMotionDone) return;
    if (stage_ == Stage::kMoving || (stage_ == Stage::kExciting && done_periods_ < periods_)) {
      if (stage_ == Stage::kExciting) ++done_periods_;
      if (done_periods_ < periods_) {
        push_command(period_);
        stage_ = Stage::kExciting;
        return;
      }
    } else if (stage_ == Stage::kExciting) {
      ++done_periods_;
    }
    stage_ = Stage::kDone;
    done_at_ = ev.t_k + rt::from_seconds(kSettleS);
  }

 public:
  std::vector<double> rms_error() const {
    std::vector<double> out;
    for (Eigen::Index i = 0; i < n_; ++i) {
      out.push_back(exciting_cycles_ > 0 ? std::sqrt(error_sq_[static_cast<std::size_t>(i)] / static_cast<double>(exciting_cycles_)) : 0.0);
    }
    return out;
  }

 private:
  daemon::MotionCycle& cycle_;
  const ident::FourierExcitation& e_;
  int periods_;
  CycleRun& run_;
  Eigen::Index n_;
  GroupCommand move_;
  GroupCommand period_;
  Stage stage_ = Stage::kEnabling;
  GroupState last_state_ = GroupState::kDisabled;
  int done_periods_ = 0;
  rt::Nanos done_at_ = 0;
  std::uint64_t sequence_ = 0;
  std::array<double, drivers::kMaxAxes> error_sq_{};
  std::uint64_t exciting_cycles_ = 0;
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
  ExcitationTask task(cycle, e, periods, run);
  // Check the trajectory the group will be sent, as the command server does, for a clear error.
  {
    control::JointVector q, qd, qdd;
    e.sample(0.0, q, qd, qdd);
    control::JointLimits limits;
    limits.velocity.resize(e.dof());
    limits.acceleration.resize(e.dof());
    limits.jerk.resize(e.dof());
    for (Eigen::Index i = 0; i < e.dof(); ++i) {
      const daemon::AxisLimits& l = cycle.group(0).params().limits[i];
      limits.velocity[i] = l.velocity_rad_s;
      limits.acceleration[i] = l.acceleration_rad_s2;
      limits.jerk[i] = l.jerk_rad_s3;
    }
    control::PlannedMotion motion;
    const control::PlanStatus status = daemon::plan_trajectory(task.period_command(), q, limits, motion);
    if (status != control::PlanStatus::kOk) {
      throw std::runtime_error("the excitation's waypoint path exceeds the axes' limits (plan status " +
                               std::to_string(static_cast<int>(status)) + "): lower --margin");
    }
  }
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
  run.seconds = run.cycles.empty() ? 0.0 : rt::to_seconds(run.cycles.back().t_k - run.cycles.front().t_k);
  return run;
}

}  // namespace motion::ident_tool
