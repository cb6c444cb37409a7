#include "fake_motiond.hpp"

#include <time.h>

#include <cmath>

namespace motion::dds::testing {

namespace {
rt::Nanos now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<rt::Nanos>(ts.tv_sec) * rt::kNanosPerSecond + ts.tv_nsec;
}
}  // namespace

FakeMotiond::FakeMotiond(Options options) : options_(std::move(options)), n_(options_.axes.size()) {
  q_.assign(n_, 0.0);
  qd_.assign(n_, 0.0);
  ref_.assign(n_, 0.0);
  target_.assign(n_, 0.0);
  jog_velocity_.assign(n_, 0.0);
  gains_.assign(n_, AxisGains{100.0, 1.0, 20.0, 0.0});

  MotiondDdsSetup setup;
  setup.participant = options_.participant;
  setup.telemetry = options_.telemetry;
  setup.period_ns = options_.period_ns;
  setup.validation.axes = options_.axes;
  setup.validation.laws = {"pid", "computed_torque"};
  dds_ = std::make_unique<MotiondDds>(setup, [this](const Command& c) { return commands_.try_push(c); });
  thread_ = std::thread([this] { run(); });
}

FakeMotiond::~FakeMotiond() {
  stop_ = true;
  thread_.join();
  dds_.reset();
}

double FakeMotiond::position(std::size_t axis) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return q_.at(axis);
}

AxisGains FakeMotiond::gains(std::size_t axis) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return gains_.at(axis);
}

std::string FakeMotiond::law() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return law_;
}

void FakeMotiond::inject_fault(int axis) { fault_request_ = axis; }
void FakeMotiond::emit_warning() { ++warning_requests_; }

void FakeMotiond::emit(rt::Severity severity, rt::EventCode code, int axis, double value, double limit) {
  rt::Event e;
  e.sequence = ++event_sequence_;
  e.cycle = cycle_.load();
  e.t_k = now_;
  e.severity = severity;
  e.code = code;
  e.axis = static_cast<std::int16_t>(axis);
  e.value = value;
  e.limit = limit;
  dds_->publish_event(e);
}

void FakeMotiond::set_state(GroupState s) {
  const GroupState old = state_.exchange(s);
  if (old != s) {
    emit(rt::Severity::kInfo, rt::EventCode::kStateChange, -1, static_cast<double>(s), static_cast<double>(old));
  }
}

void FakeMotiond::apply(const Command& c) {
  ++applied_;
  switch (c.kind) {
    case CommandKind::kEnable:
      if (state_ == GroupState::kDisabled) {
        set_state(GroupState::kEnabling);
        enable_countdown_ = 3;
      }
      break;
    case CommandKind::kDisable:
      set_state(GroupState::kDisabled);
      break;
    case CommandKind::kQuickStop:
      emit(rt::Severity::kWarning, rt::EventCode::kQuickStop, -1, 0.0, 0.0);
      set_state(GroupState::kStopping);
      break;
    case CommandKind::kFaultReset:
      set_state(GroupState::kDisabled);
      break;
    case CommandKind::kMove:
      for (std::size_t i = 0; i < c.axis_count; ++i) target_[c.axes[i]] = c.values[i];
      move_velocity_ = c.velocity_limit_rad_s > 0.0 ? c.velocity_limit_rad_s : 1.0;
      set_state(GroupState::kMoving);
      break;
    case CommandKind::kTrajectory:
      // The fake goes straight for the last waypoint; timing is the real daemon's business.
      for (std::size_t i = 0; i < c.axis_count; ++i) target_[c.axes[i]] = c.waypoints[c.waypoint_count - 1].positions_rad[i];
      set_state(GroupState::kMoving);
      break;
    case CommandKind::kJog:
      for (std::size_t i = 0; i < c.axis_count; ++i) jog_velocity_[c.axes[i]] = c.values[i];
      jog_deadline_ = c.received + c.deadline_ns;
      set_state(GroupState::kMoving);
      break;
    case CommandKind::kSetGains: {
      std::lock_guard<std::mutex> lock(mutex_);
      for (std::size_t i = 0; i < c.axis_count; ++i) gains_[c.axes[i]] = c.gains;
      break;
    }
    case CommandKind::kSetLaw: {
      std::lock_guard<std::mutex> lock(mutex_);
      law_ = c.law.data();
      break;
    }
    case CommandKind::kMoveCartesian:
      break;  // the fake's arm has no tool point (motiond itself refuses the command then)
    case CommandKind::kImpedanceGains:
    case CommandKind::kForceTarget:
    case CommandKind::kForceClear:
      break;  // the fake's law is PID (motiond itself refuses these then)
    case CommandKind::kIdentify:
      break;  // the fake identifies nothing (motiond itself: tests/integration/identification)
  }
}

void FakeMotiond::step() {
  const double dt = rt::to_seconds(options_.period_ns);
  std::lock_guard<std::mutex> lock(mutex_);
  const GroupState s = state_.load();
  bool all_there = true;
  bool jogging = false;
  for (std::size_t i = 0; i < n_; ++i) {
    if (s == GroupState::kMoving) {
      if (jog_velocity_[i] != 0.0) {
        jogging = true;
        ref_[i] += jog_velocity_[i] * dt;
      } else {
        const double step = std::clamp(target_[i] - ref_[i], -move_velocity_ * dt, move_velocity_ * dt);
        ref_[i] += step;
        if (std::abs(target_[i] - ref_[i]) > 1e-12) all_there = false;
      }
    }
    const double q_old = q_[i];
    if (s == GroupState::kEnabled || s == GroupState::kMoving) q_[i] += 0.3 * (ref_[i] - q_[i]);
    qd_[i] = (q_[i] - q_old) / dt;
    if (s == GroupState::kDisabled || s == GroupState::kFault) ref_[i] = target_[i] = q_[i];
  }
  if (s == GroupState::kMoving && jogging && now_ >= jog_deadline_) {
    emit(rt::Severity::kWarning, rt::EventCode::kCommandDeadline, -1, 0.0, 0.0);
    std::fill(jog_velocity_.begin(), jog_velocity_.end(), 0.0);
    target_ = ref_;
    set_state(GroupState::kEnabled);
  } else if (s == GroupState::kMoving && !jogging && all_there) {
    emit(rt::Severity::kInfo, rt::EventCode::kMotionDone, -1, 0.0, 0.0);
    set_state(GroupState::kEnabled);
  }
}

void FakeMotiond::run() {
  rt::Nanos next = now_ns();
  std::uint64_t k = 0;
  while (!stop_) {
    next += options_.period_ns;
    timespec ts{static_cast<time_t>(next / rt::kNanosPerSecond), static_cast<long>(next % rt::kNanosPerSecond)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    now_ = now_ns();
    stats_.wake_latency.record(now_ - next);
    cycle_ = k;

    Command c;
    while (commands_.try_pop(c)) apply(c);
    const int fault = fault_request_.exchange(-1);
    if (fault >= 0) {
      emit(rt::Severity::kFault, rt::EventCode::kDriveFault, fault, 0.0, 0.0);
      set_state(GroupState::kFault);
    }
    for (int w = warning_requests_.exchange(0); w > 0; --w) {
      emit(rt::Severity::kWarning, rt::EventCode::kTorqueSaturated, 0, 1.0, 1.0);
    }
    if (state_ == GroupState::kEnabling && --enable_countdown_ <= 0) set_state(GroupState::kEnabled);
    if (state_ == GroupState::kStopping) set_state(GroupState::kDisabled);
    step();

    CycleTelemetry t;
    t.cycle = k;
    t.t_k = next;
    t.measured = now_;
    t.group_state = state_.load();
    t.axis_count = static_cast<std::uint8_t>(n_);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (std::size_t i = 0; i < n_; ++i) {
        AxisTelemetry& a = t.axes[i];
        a.position_rad = q_[i];
        a.velocity_rad_s = qd_[i];
        a.torque_nm = gains_[i].kp * (ref_[i] - q_[i]);
        a.reference_rad = ref_[i];
        a.following_error_rad = ref_[i] - q_[i];
        a.drive_state = t.group_state == GroupState::kFault ? 7 : (t.group_state == GroupState::kDisabled ? 1 : 4);
        a.mode = 8;
      }
    }
    dds_->publish_cycle(t);
    ++stats_.cycles;

    if (dds_->stats_due(now_)) {
      StatsReport r;
      r.stamp = now_;
      r.period = options_.period_ns;
      r.loop = stats_;
      r.drops.command = commands_.dropped();
      r.config_hash = "fake";
      r.version = "test";
      r.group_state = state_.load();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        r.law = law_;
        r.gains = gains_;
      }
      dds_->publish_stats(r);
    }
    ++k;
  }
  dds_->flush();
}

}  // namespace motion::dds::testing
