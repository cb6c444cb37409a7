#include "daemon/service/dds_link.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <spdlog/spdlog.h>

#include "config/hash.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/cartesian_limits.hpp"
#include "daemon/assembly/group_factory.hpp"
#include "daemon/assembly/group_model.hpp"
#include "daemon/assembly/kinematics_factory.hpp"
#include "daemon/assembly/law_factory.hpp"
#include "daemon/cycle/trajectory_command.hpp"
#include "daemon/service/identification_setup.hpp"
#include "dds/command_types.hpp"
#include "dds/motiond_dds.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "rt/clock.hpp"

namespace motion::daemon {

// The layers agree on their capacities (rt/capacities.hpp).
static_assert(dds::kMaxAxes == rt::kMaxAxes, "a telemetry sample holds every axis of a group");
static_assert(dds::kMaxWaypoints <= GroupCommand::kMaxWaypoints, "every trajectory DDS accepts fits one command");

namespace {

dds::GroupState wire_state(GroupState s, bool moving) {
  switch (s) {
    case GroupState::kDisabled:
    case GroupState::kFinished: return dds::GroupState::kDisabled;
    case GroupState::kEnabling: return dds::GroupState::kEnabling;
    case GroupState::kEnabled: return moving ? dds::GroupState::kMoving : dds::GroupState::kEnabled;
    case GroupState::kStopping:
    case GroupState::kShutdown: return dds::GroupState::kStopping;
    case GroupState::kFault: return dds::GroupState::kFault;
  }
  return dds::GroupState::kDisabled;
}

dds::MotiondDdsSetup make_setup(const config::Config& c) {
  dds::MotiondDdsSetup s;
  const config::DdsConfig& d = c.dds;
  s.participant.domain_id = d.domain_id;
  s.participant.name = d.participant_name;
  s.participant.transport.shared_memory = d.shared_memory;
  s.participant.transport.udp_interfaces = d.udp_interfaces;
  s.participant.transport.initial_peers = d.initial_peers;
  if (d.security.enabled) {
    s.participant.security = dds::SecurityConfig::from_pki_dir(d.security.pki_dir, d.security.identity);
    s.participant.security.enabled = true;
  }
  s.telemetry.state_decimation = d.state_decimation;
  s.telemetry.state_batch = d.state_batch;
  s.telemetry.joint_states_rate_hz = d.joint_states_rate_hz;
  s.telemetry.stats_rate_hz = d.stats_rate_hz;
  s.telemetry.frame_id = d.frame_id;
  s.period_ns = c.rt.period_us * rt::kNanosPerMicro;
  const config::GroupConfig& g = c.groups.front();
  for (const auto& name : g.axes) {
    const config::AxisConfig& a = find_axis(c, name);
    s.validation.axes.push_back({a.name, a.position_min_rad, a.position_max_rad, a.velocity_limit_rad_s,
                                 a.acceleration_limit_rad_s2, a.jerk_limit_rad_s3});
  }
  s.validation.group = g.name;
  s.validation.laws.clear();  // the context's default names pid alone
  for (const config::LawKind law : prepared_laws(c, g)) s.validation.laws.emplace_back(config::word_of(law));
  return s;
}

control::MotionShape shape_of(dds::TrajectoryType t) {
  switch (t) {
    case dds::TrajectoryType::kTrapezoidal: return control::MotionShape::kTrapezoid;
    case dds::TrajectoryType::kJerkLimited: return control::MotionShape::kSCurve;
    case dds::TrajectoryType::kQuintic: break;
  }
  return control::MotionShape::kQuintic;
}

/// A validated network command as the cycle takes it; false when the cycle has no such command.
bool translate(const dds::Command& in, std::size_t axis_count, const std::vector<config::LawKind>& laws, GroupCommand& out) {
  out = GroupCommand{};
  out.group = 0;
  out.sequence = in.request_id;
  out.axis_mask = 0;
  for (std::size_t i = 0; i < in.axis_count; ++i) out.axis_mask = static_cast<std::uint8_t>(out.axis_mask | (1u << in.axes[i]));
  if (in.axis_count == 0) out.axis_mask = static_cast<std::uint8_t>((1u << axis_count) - 1u);
  for (std::size_t i = 0; i < in.axis_count; ++i) {
    out.target_rad[in.axes[i]] = in.values[i];
    out.velocity_rad_s[in.axes[i]] = in.values[i];
  }
  switch (in.kind) {
    case dds::CommandKind::kEnable: out.type = GroupCommand::Type::kEnable; return true;
    case dds::CommandKind::kDisable: out.type = GroupCommand::Type::kDisable; return true;
    case dds::CommandKind::kQuickStop: out.type = GroupCommand::Type::kQuickStop; return true;
    case dds::CommandKind::kFaultReset: out.type = GroupCommand::Type::kFaultReset; return true;
    case dds::CommandKind::kMove:
      out.type = GroupCommand::Type::kMove;
      out.shape = shape_of(in.trajectory);
      out.velocity_limit_rad_s = in.velocity_limit_rad_s;
      out.acceleration_limit_rad_s2 = in.acceleration_limit_rad_s2;
      out.jerk_limit_rad_s3 = in.jerk_limit_rad_s3;
      return true;
    case dds::CommandKind::kJog:
      out.type = GroupCommand::Type::kJog;
      out.deadline_ns = in.deadline_ns;
      return true;
    case dds::CommandKind::kSetGains:
      out.type = GroupCommand::Type::kSetGains;
      out.gains = {in.gains.kp, in.gains.ki, in.gains.kd, in.gains.kaw};
      return true;
    case dds::CommandKind::kTrajectory:
      if (in.waypoint_count > GroupCommand::kMaxWaypoints) return false;
      out.type = GroupCommand::Type::kTrajectory;
      out.velocity_limit_rad_s = in.velocity_limit_rad_s;
      out.acceleration_limit_rad_s2 = in.acceleration_limit_rad_s2;
      out.jerk_limit_rad_s3 = in.jerk_limit_rad_s3;
      out.waypoint_count = in.waypoint_count;
      for (std::size_t w = 0; w < in.waypoint_count; ++w) {
        out.waypoint_time_s[w] = in.waypoints[w].time_s;
        for (std::size_t i = 0; i < in.axis_count; ++i) out.waypoint_rad[w][in.axes[i]] = in.waypoints[w].positions_rad[i];
      }
      return true;
    case dds::CommandKind::kMoveCartesian:
      out.type = GroupCommand::Type::kCartesianMove;
      out.cartesian_target_m = in.cartesian_target_m;
      out.duration_s = in.duration_s;
      out.checked_from_rad = in.checked_from_rad;
      return true;
    case dds::CommandKind::kImpedanceGains:
      out.type = GroupCommand::Type::kImpedanceGains;
      out.task_axis = in.task_axis;
      out.stiffness = in.stiffness;
      out.damping = in.damping;
      return true;
    case dds::CommandKind::kForceTarget:
      out.type = GroupCommand::Type::kForceTarget;
      out.task_axis = in.task_axis;
      out.force_n = in.force_n;
      return true;
    case dds::CommandKind::kForceClear:
      out.type = GroupCommand::Type::kForceClear;
      out.task_axis = in.task_axis;
      return true;
    case dds::CommandKind::kIdentify: return false;  // the daemon's identification run takes it, not the cycle
    case dds::CommandKind::kSetLaw: {
      const std::optional<config::LawKind> law = config::parse_word<config::LawKind>(in.law.data());
      const auto it = law ? std::find(laws.begin(), laws.end(), *law) : laws.end();
      if (it == laws.end()) return false;  // validation knows the same list; never here
      out.type = GroupCommand::Type::kSetLaw;
      out.law_index = static_cast<std::uint8_t>(it - laws.begin());
      return true;
    }
  }
  return false;
}

}  // namespace

DdsLink::DdsLink(const config::Config& config, rt::CycleLoop& loop, MotionCycle& cycle)
    : loop_(loop),
      cycle_(cycle),
      config_hash_(config::config_hash(config)),
      laws_(prepared_laws(config, config.groups.front())),
      report_(std::make_unique<dds::StatsReport>()) {
  const std::size_t axis_count = config.groups.front().axes.size();
  auto handler = [this, axis_count](const dds::Command& command) {
    if (command.kind == dds::CommandKind::kIdentify) {
      // Checked by check_identify; false only if another run started in between ("busy").
      return identification_ && identification_->start(command.request_id, command.duration_s, command.path.data());
    }
    GroupCommand c;
    if (!translate(command, axis_count, laws_, c)) return false;  // answered "busy"; see the reply log
    if (!push(c)) {
      ++commands_dropped_;
      return false;
    }
    return true;
  };
  auto observer = [](const dds::CommandRequest& request, const dds::Reply& reply) {
    if (reply.accepted) {
      spdlog::info("command {} #{} from {}: accepted", static_cast<int>(request.kind), request.request_id, request.client_id);
    } else {
      spdlog::warn("command {} #{} from {}: rejected: {}: {}", static_cast<int>(request.kind), request.request_id,
                   request.client_id, dds::reject_reason_name(reply.reason), reply.message);
    }
  };
  const config::GroupConfig& g = config.groups.front();
  axis_count_ = g.axes.size();
  axis_limits_ = group_joint_limits(config, g);
  last_reference_.setZero(static_cast<Eigen::Index>(axis_count_));
  scratch_ = std::make_unique<control::PlannedMotion>();
  kinematics_ = group_kinematics(config, g);
  no_kinematics_ = no_kinematics_reason(config, g);
  axis_names_ = g.axes;
  dds::MotiondDdsSetup setup = make_setup(config);
  setup.validation.motion_check = [this](dds::Command& c) { return check_motion(c); };
  setup.validation.state_check = [this](const dds::Command& c) { return check_state(c); };
  setup.validation.impedance_check = [this](const dds::Command& c) { return check_impedance(c); };
  setup.validation.identify_check = [this](const dds::Command& c, dds::RejectReason& r) { return check_identify(c, r); };
  identification_ = make_identification(config, g, [this](const GroupCommand& c) { return push(c); }, no_identification_);
  // The command thread's own impedance law (the cycle has its own), to put each impedance
  // command to the law's own rules before it is queued.
  if (std::find(laws_.begin(), laws_.end(), config::LawKind::kImpedance) != laws_.end()) {
    impedance_checker_ = std::make_unique<LawBundle>(make_law(config, g, config::LawKind::kImpedance, group_model(config, g)));
    impedance_inertia_.clear();
    for (const auto& a : g.impedance.axes) impedance_inertia_.push_back(a.inertia);
  }
  last_position_.setZero(static_cast<Eigen::Index>(axis_count_));
  for (const config::BusConfig& b : config.buses) report_->buses.push_back({b.name, std::string(config::word_of(b.backend)), {}});
  dds_ = std::make_unique<dds::MotiondDds>(setup, handler, observer);
  spdlog::info("dds: domain {}, publishing motiond/state, motiond/stats, motiond/events, rt/joint_states",
               config.dds.domain_id);
}

// The command server (whose thread starts runs) goes first, then the identification run (whose
// worker it joins); the cycle, which the worker's commands go to, outlives both.
DdsLink::~DdsLink() {
  dds_.reset();
  identification_.reset();
}

bool DdsLink::push(const GroupCommand& c) {
  std::lock_guard<std::mutex> lock(push_mutex_);
  return cycle_.remote_commands().try_push(c);
}

std::string DdsLink::check_motion(dds::Command& command) {
  if (command.kind == dds::CommandKind::kMoveCartesian) {
    if (!kinematics_) return {};  // check_state says why
    control::JointVector from;
    {
      std::lock_guard<std::mutex> lock(reference_mutex_);
      if (!have_reference_) return "the group's position is not known yet";
      from = last_reference_;
    }
    // Walked here, before anything moves; the cycle runs exactly this line, from exactly there.
    const control::Vec3 target(command.cartesian_target_m[0], command.cartesian_target_m[1], command.cartesian_target_m[2]);
    const LinePlan plan = plan_cartesian_line(*kinematics_, from, target, command.duration_s, axis_limits_, axis_names_);
    if (!plan.refusal.empty()) return plan.refusal;
    command.duration_s = plan.duration_s;
    for (Eigen::Index i = 0; i < from.size(); ++i) command.checked_from_rad[static_cast<std::size_t>(i)] = from[i];
    return {};
  }
  if (command.kind != dds::CommandKind::kTrajectory) return {};
  GroupCommand c;
  if (!translate(command, axis_count_, laws_, c)) return {};
  std::lock_guard<std::mutex> lock(reference_mutex_);
  if (!have_reference_) return {};  // nothing seen yet: the cycle decides
  switch (plan_trajectory(c, last_reference_, axis_limits_, *scratch_)) {
    case control::PlanStatus::kOk: return {};
    case control::PlanStatus::kExceedsLimits:
      return "the trajectory needs more than the velocity, acceleration or jerk limits from where the group is; "
             "allow more time between waypoints";
    case control::PlanStatus::kInvalidLimits: return "a velocity, acceleration or jerk bound is not positive";
    case control::PlanStatus::kInvalidInput: return "the waypoints do not make a path (times or positions)";
  }
  return {};
}

void DdsLink::on_sample(const CycleSample& s) {
  if (s.group != 0) return;  // the DDS side speaks for the first group
  dds::CycleTelemetry t;
  t.cycle = s.cycle;
  t.t_k = s.t_k;
  t.measured = s.t_k;
  moving_ = false;
  for (std::size_t i = 0; i < s.axis_count; ++i) moving_ = moving_ || s.reference_velocity_rad_s[i] != 0.0;
  t.group_state = wire_state(s.state, moving_);
  law_index_ = s.law;
  {
    std::lock_guard<std::mutex> lock(reference_mutex_);
    for (std::size_t i = 0; i < s.axis_count && i < axis_count_; ++i) {
      last_reference_[static_cast<Eigen::Index>(i)] = s.reference_rad[i];
      last_position_[static_cast<Eigen::Index>(i)] = s.position_rad[i];
    }
    have_reference_ = true;
    checked_law_index_ = s.law;
  }
  t.axis_count = s.axis_count;
  for (std::size_t i = 0; i < s.axis_count && i < t.axes.size(); ++i) {
    auto& a = t.axes[i];
    a.position_rad = s.position_rad[i];
    a.velocity_rad_s = s.velocity_rad_s[i];
    a.torque_nm = s.torque_nm[i];
    a.reference_rad = s.reference_rad[i];
    a.following_error_rad = s.following_error_rad[i];
    a.statusword = s.statusword[i];
    a.drive_state = static_cast<std::uint8_t>(drivers::cia402::decode_state(s.statusword[i]));
    a.mode = static_cast<std::int8_t>(s.mode[i]);
    a.torque_measured_nm = s.torque_measured_nm[i];
  }
  t.tcp_valid = s.tcp_valid;
  t.tcp_m = s.tcp_m;
  t.tcp_quaternion = s.tcp_quaternion;
  t.impedance = s.impedance;
  t.wrench = s.wrench;
  t.force_target_n = s.force_target_n;
  last_state_ = s.state;
  dds_->publish_cycle(t);
  if (identification_) identification_->on_sample(s);
}

void DdsLink::on_event(const rt::Event& event) { dds_->publish_event(event); }

void DdsLink::tick() {
  // motiond/state goes out in batches of dds.state_batch as configured: a partly filled batch is
  // written only when the publisher closes (a flush on every tick would cut them short).
  const rt::Nanos now = rt::monotonic_now();
  // An identification's phase change goes out at once, so motionctl shows it as it happens.
  const std::uint64_t changes = identification_ ? identification_->changes() : 0;
  const bool due = dds_->stats_due(now);
  if (!due && changes == identification_published_) return;
  identification_published_ = changes;
  dds::StatsReport* report = report_.get();
  report->stamp = now;
  report->period = loop_.config().period_ns;
  loop_.read_full_stats(report->loop);  // unchanged when nothing new: the last copy stays
  // Each bus's newest copy, as for the loop's.
  for (std::size_t i = 0; i < report->buses.size() && i < cycle_.bus_count(); ++i) cycle_.read_diagnostics(i, report->buses[i].figures);
  report->drops.state = cycle_.samples().dropped();
  report->drops.event = cycle_.events().dropped();
  report->drops.command = commands_dropped_;
  report->config_hash = config_hash_;
  report->version = "motiond 0.1.0";
  report->law = config::word_of(law_index_ < laws_.size() ? laws_[law_index_] : laws_.front());
  report->group_state = wire_state(last_state_, moving_);
  if (identification_) report->identification = identification_->status();
  dds_->publish_stats(*report);
}

}  // namespace motion::daemon
