#include "dds/command_validation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

namespace motion::dds {

namespace {

Verdict reject(RejectReason reason, std::string message) {
  Verdict v;
  v.reason = reason;
  v.message = std::move(message);
  return v;
}

std::optional<std::size_t> resolve_axis(const std::string& token, const ValidationContext& context) {
  for (std::size_t i = 0; i < context.axes.size(); ++i) {
    if (context.axes[i].name == token) return i;
  }
  std::size_t index = 0;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, index);
  if (!token.empty() && ec == std::errc() && ptr == end && index < context.axes.size()) return index;
  return std::nullopt;
}

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

bool needs_axes(CommandKind kind) {
  return kind == CommandKind::kMove || kind == CommandKind::kTrajectory || kind == CommandKind::kJog ||
         kind == CommandKind::kSetGains;
}

bool motion_kind(CommandKind kind) {
  return kind == CommandKind::kMove || kind == CommandKind::kTrajectory || kind == CommandKind::kJog ||
         kind == CommandKind::kMoveCartesian;
}

std::optional<Verdict> check_state(CommandKind kind, GroupState state) {
  const std::string in = std::string(" in state ") + group_state_name(state);
  switch (kind) {
    case CommandKind::kEnable:
      if (state == GroupState::kFault) return reject(RejectReason::kWrongState, "enable refused" + in + ": fault-reset first");
      if (state == GroupState::kStopping) return reject(RejectReason::kWrongState, "enable refused" + in);
      break;
    case CommandKind::kFaultReset:
      if (state != GroupState::kFault) return reject(RejectReason::kWrongState, "fault-reset refused" + in + ": no fault latched");
      break;
    case CommandKind::kMove:
    case CommandKind::kTrajectory:
    case CommandKind::kJog:
      if (state != GroupState::kEnabled && state != GroupState::kMoving) {
        return reject(RejectReason::kWrongState, std::string(command_kind_name(kind)) + " refused" + in + ": enable first");
      }
      break;
    case CommandKind::kSetLaw:
      if (state != GroupState::kDisabled) return reject(RejectReason::kWrongState, "set-law refused" + in + ": only while disabled");
      break;
    case CommandKind::kMoveCartesian:
      // From rest only: the line is walked from where the group stands.
      if (state == GroupState::kMoving) return reject(RejectReason::kWrongState, "move-cartesian refused" + in + ": wait for the motion to end");
      if (state != GroupState::kEnabled) return reject(RejectReason::kWrongState, "move-cartesian refused" + in + ": enable first");
      break;
    case CommandKind::kDisable:
    case CommandKind::kQuickStop:
    case CommandKind::kSetGains:
    case CommandKind::kImpedanceGains:  // the law in use decides (the owner's state check)
    case CommandKind::kForceClear:
      break;
    case CommandKind::kIdentify:
      // The excitation starts with a move from rest, as a trajectory does, on an enabled group.
      if (state == GroupState::kMoving) return reject(RejectReason::kWrongState, "identify refused" + in + ": wait for the motion to end");
      if (state != GroupState::kEnabled) return reject(RejectReason::kWrongState, "identify refused" + in + ": enable first");
      break;
    case CommandKind::kForceTarget:
      // The reach check takes the measured pose, and the force loop acts only while tracking.
      if (state != GroupState::kEnabled && state != GroupState::kMoving) {
        return reject(RejectReason::kWrongState, "force refused" + in + ": enable first");
      }
      break;
  }
  return std::nullopt;
}

bool impedance_kind(CommandKind kind) {
  return kind == CommandKind::kImpedanceGains || kind == CommandKind::kForceTarget || kind == CommandKind::kForceClear;
}

/// The task axis of an impedance or force command: its index, or why not.
std::optional<Verdict> check_task_axis(const CommandRequest& request, Command& cmd) {
  static constexpr const char* kNames[] = {"x", "y", "z", "rx", "ry", "rz"};
  const bool force = cmd.kind != CommandKind::kImpedanceGains;
  const std::size_t count = force ? 3 : 6;  // forces act along translation axes only
  for (std::size_t i = 0; i < count; ++i) {
    if (request.task_axis == kNames[i]) {
      cmd.task_axis = static_cast<std::uint8_t>(i);
      return std::nullopt;
    }
  }
  return reject(RejectReason::kUnknownAxis, "unknown task axis '" + request.task_axis + "' (" +
                                                (force ? "x, y or z: forces act along translations" : "x, y, z, rx, ry or rz") + ")");
}

// A requested v/a/j bound: 0 means "the axis limit"; otherwise positive, finite, and not above
// the tightest limit of the listed axes.
std::optional<Verdict> check_bound(const char* what, double requested, double axis_limit, const std::string& axis) {
  if (!std::isfinite(requested)) return reject(RejectReason::kNonFinite, std::string(what) + " is not finite");
  if (requested < 0.0) return reject(RejectReason::kOutOfLimits, std::string(what) + " " + fmt(requested) + " is negative");
  if (requested > axis_limit) {
    return reject(RejectReason::kOutOfLimits, std::string(what) + " " + fmt(requested) + " above the limit " +
                                                  fmt(axis_limit) + " of axis " + axis);
  }
  return std::nullopt;
}

std::optional<Verdict> check_position(double q, const AxisLimits& axis, const std::string& field) {
  if (!std::isfinite(q)) return reject(RejectReason::kNonFinite, field + " of axis " + axis.name + " is not finite");
  if (q < axis.position_min_rad || q > axis.position_max_rad) {
    return reject(RejectReason::kOutOfLimits, field + " " + fmt(q) + " rad of axis " + axis.name + " outside [" +
                                                  fmt(axis.position_min_rad) + ", " + fmt(axis.position_max_rad) + "]");
  }
  return std::nullopt;
}

/// An identify command's own fields: the group served, a positive finite duration, an absolute
/// path that fits the command.
std::optional<Verdict> check_identify(const CommandRequest& request, const ValidationContext& context, Command& cmd) {
  if (!request.group.empty() && request.group != context.group) {
    return reject(RejectReason::kMalformed, "unknown group '" + request.group + "' (motiond serves group '" + context.group +
                                                "' over DDS)");
  }
  if (!std::isfinite(request.duration_s)) return reject(RejectReason::kNonFinite, "identify: duration is not finite");
  if (!(request.duration_s > 0.0)) {
    return reject(RejectReason::kOutOfLimits, "identify: duration " + fmt(request.duration_s) + " s is not positive");
  }
  if (request.path.empty() || request.path.front() != '/') {
    return reject(RejectReason::kMalformed, "identify: output path '" + request.path +
                                                "' is not absolute (motiond writes it; its working directory is not the client's)");
  }
  if (request.path.size() > kMaxPath) {
    return reject(RejectReason::kMalformed, "identify: output path longer than " + std::to_string(kMaxPath) + " characters");
  }
  cmd.duration_s = request.duration_s;
  std::copy(request.path.begin(), request.path.end(), cmd.path.begin());
  return std::nullopt;
}

}  // namespace

Verdict validate_command(const CommandRequest& request, const ValidationContext& context) {
  if (request.kind < kCommandKindMin || request.kind > kCommandKindMax) {
    return reject(RejectReason::kMalformed, "unknown command kind " + std::to_string(request.kind));
  }
  const auto kind = static_cast<CommandKind>(request.kind);
  if (auto v = check_state(kind, context.state)) return *v;

  Verdict out;
  Command& cmd = out.command;
  cmd.request_id = request.request_id;
  cmd.kind = kind;

  // Axes: every command that names axes must name at least one, each once, each known.
  if (needs_axes(kind)) {
    if (request.axes.empty()) return reject(RejectReason::kMalformed, std::string(command_kind_name(kind)) + " names no axis");
    if (request.axes.size() > kMaxAxes || request.axes.size() > context.axes.size()) {
      return reject(RejectReason::kMalformed, "more axes listed than the group has");
    }
    for (std::size_t i = 0; i < request.axes.size(); ++i) {
      auto index = resolve_axis(request.axes[i], context);
      if (!index) return reject(RejectReason::kUnknownAxis, "unknown axis '" + request.axes[i] + "'");
      for (std::size_t j = 0; j < i; ++j) {
        if (cmd.axes[j] == *index) return reject(RejectReason::kMalformed, "axis " + context.axes[*index].name + " listed twice");
      }
      cmd.axes[i] = static_cast<std::uint8_t>(*index);
    }
    cmd.axis_count = static_cast<std::uint8_t>(request.axes.size());
  }
  auto axis_of = [&](std::size_t i) -> const AxisLimits& { return context.axes[cmd.axes[i]]; };

  if (kind == CommandKind::kMove || kind == CommandKind::kJog) {
    if (request.values.size() != request.axes.size()) {
      return reject(RejectReason::kMalformed, std::to_string(request.values.size()) + " values for " +
                                                  std::to_string(request.axes.size()) + " axes");
    }
  }

  if (kind == CommandKind::kMoveCartesian) {
    if (!request.group.empty() && request.group != context.group) {
      return reject(RejectReason::kMalformed, "unknown group '" + request.group + "' (motiond serves group '" + context.group +
                                                  "' over DDS)");
    }
    if (request.values.size() != 3) {
      return reject(RejectReason::kMalformed, "move-cartesian needs x, y, z, got " + std::to_string(request.values.size()) + " values");
    }
    for (std::size_t k = 0; k < 3; ++k) {
      if (!std::isfinite(request.values[k])) return reject(RejectReason::kNonFinite, std::string("target ") + "xyz"[k] + " is not finite");
      cmd.cartesian_target_m[k] = request.values[k];
    }
    if (!std::isfinite(request.duration_s)) return reject(RejectReason::kNonFinite, "duration is not finite");
    if (request.duration_s < 0.0) return reject(RejectReason::kOutOfLimits, "duration " + fmt(request.duration_s) + " s is negative");
    cmd.duration_s = request.duration_s;
  }

  if (kind == CommandKind::kIdentify) {
    if (auto v = check_identify(request, context, cmd)) return *v;
  }

  if (impedance_kind(kind)) {
    if (!request.group.empty() && request.group != context.group) {
      return reject(RejectReason::kMalformed, "unknown group '" + request.group + "' (motiond serves group '" + context.group +
                                                  "' over DDS)");
    }
    if (auto v = check_task_axis(request, cmd)) return *v;
  }

  if (motion_kind(kind) && kind != CommandKind::kJog && kind != CommandKind::kMoveCartesian) {
    if (request.trajectory_type >= kTrajectoryTypeCount) {
      return reject(RejectReason::kMalformed, "unknown trajectory type " + std::to_string(request.trajectory_type));
    }
    cmd.trajectory = static_cast<TrajectoryType>(request.trajectory_type);
    for (std::size_t i = 0; i < cmd.axis_count; ++i) {
      const AxisLimits& axis = axis_of(i);
      if (auto v = check_bound("velocity limit", request.velocity_limit_rad_s, axis.velocity_limit_rad_s, axis.name)) return *v;
      if (auto v = check_bound("acceleration limit", request.acceleration_limit_rad_s2, axis.acceleration_limit_rad_s2, axis.name)) return *v;
      if (auto v = check_bound("jerk limit", request.jerk_limit_rad_s3, axis.jerk_limit_rad_s3, axis.name)) return *v;
    }
    cmd.velocity_limit_rad_s = request.velocity_limit_rad_s;
    cmd.acceleration_limit_rad_s2 = request.acceleration_limit_rad_s2;
    cmd.jerk_limit_rad_s3 = request.jerk_limit_rad_s3;
  }

  switch (kind) {
    case CommandKind::kMove:
      for (std::size_t i = 0; i < cmd.axis_count; ++i) {
        if (auto v = check_position(request.values[i], axis_of(i), "target")) return *v;
        cmd.values[i] = request.values[i];
      }
      break;

    case CommandKind::kTrajectory: {
      if (request.waypoints.empty()) return reject(RejectReason::kMalformed, "trajectory has no waypoints");
      if (request.waypoints.size() > kMaxWaypoints) {
        return reject(RejectReason::kMalformed, "trajectory has more than " + std::to_string(kMaxWaypoints) + " waypoints");
      }
      double previous_t = 0.0;
      for (std::size_t w = 0; w < request.waypoints.size(); ++w) {
        const WaypointRequest& wp = request.waypoints[w];
        const std::string label = "waypoint " + std::to_string(w);
        if (wp.positions_rad.size() != cmd.axis_count) {
          return reject(RejectReason::kMalformed, label + " has " + std::to_string(wp.positions_rad.size()) +
                                                      " positions for " + std::to_string(cmd.axis_count) + " axes");
        }
        if (!std::isfinite(wp.time_s)) return reject(RejectReason::kNonFinite, label + " time is not finite");
        if (wp.time_s <= previous_t) {
          return reject(RejectReason::kMalformed, label + " time " + fmt(wp.time_s) + " s not after " + fmt(previous_t) + " s");
        }
        for (std::size_t i = 0; i < cmd.axis_count; ++i) {
          if (auto v = check_position(wp.positions_rad[i], axis_of(i), label + " position")) return *v;
          // Between two waypoints the mean speed is a lower bound on the peak speed, so a
          // segment faster than the limit on average can never be followed.
          if (w > 0) {
            const double speed = std::abs(wp.positions_rad[i] - request.waypoints[w - 1].positions_rad[i]) / (wp.time_s - previous_t);
            if (speed > axis_of(i).velocity_limit_rad_s) {
              return reject(RejectReason::kOutOfLimits, label + " needs " + fmt(speed) + " rad/s on axis " + axis_of(i).name +
                                                            ", above its limit " + fmt(axis_of(i).velocity_limit_rad_s));
            }
          }
          cmd.waypoints[w].positions_rad[i] = wp.positions_rad[i];
        }
        cmd.waypoints[w].time_s = wp.time_s;
        previous_t = wp.time_s;
      }
      cmd.waypoint_count = static_cast<std::uint8_t>(request.waypoints.size());
      break;
    }

    case CommandKind::kJog:
      for (std::size_t i = 0; i < cmd.axis_count; ++i) {
        const AxisLimits& axis = axis_of(i);
        const double v = request.values[i];
        if (!std::isfinite(v)) return reject(RejectReason::kNonFinite, "jog velocity of axis " + axis.name + " is not finite");
        if (std::abs(v) > axis.velocity_limit_rad_s) {
          return reject(RejectReason::kOutOfLimits, "jog velocity " + fmt(v) + " rad/s of axis " + axis.name +
                                                        " above its limit " + fmt(axis.velocity_limit_rad_s));
        }
        cmd.values[i] = v;
      }
      if (request.deadline_ns <= 0 || request.deadline_ns > context.max_jog_deadline_ns) {
        return reject(RejectReason::kOutOfLimits, "jog deadline " + std::to_string(request.deadline_ns) + " ns outside (0, " +
                                                      std::to_string(context.max_jog_deadline_ns) + "]");
      }
      cmd.deadline_ns = request.deadline_ns;
      break;

    case CommandKind::kSetGains: {
      const AxisGains& g = request.gains;
      const double fields[] = {g.kp, g.ki, g.kd, g.kaw};
      const char* names[] = {"kp", "ki", "kd", "kaw"};
      for (std::size_t i = 0; i < 4; ++i) {
        if (!std::isfinite(fields[i])) return reject(RejectReason::kNonFinite, std::string("gain ") + names[i] + " is not finite");
        if (fields[i] < 0.0) return reject(RejectReason::kOutOfLimits, std::string("gain ") + names[i] + " " + fmt(fields[i]) + " is negative");
      }
      cmd.gains = g;
      break;
    }

    case CommandKind::kSetLaw:
      if (request.law.size() > kMaxLawName ||
          std::find(context.laws.begin(), context.laws.end(), request.law) == context.laws.end()) {
        std::string known;
        for (const auto& l : context.laws) known += (known.empty() ? "" : ", ") + l;
        return reject(RejectReason::kMalformed, "unknown law '" + request.law + "' (known: " + known + ")");
      }
      std::copy(request.law.begin(), request.law.end(), cmd.law.begin());
      break;

    case CommandKind::kImpedanceGains:
      if (!std::isfinite(request.stiffness) || !std::isfinite(request.damping)) {
        return reject(RejectReason::kNonFinite, "stiffness or damping is not finite");
      }
      if (!(request.stiffness > 0.0) || !(request.damping > 0.0)) {
        return reject(RejectReason::kOutOfLimits, "stiffness " + fmt(request.stiffness) + " and damping " +
                                                      fmt(request.damping) + " must be > 0");
      }
      cmd.stiffness = request.stiffness;
      cmd.damping = request.damping;
      break;

    case CommandKind::kForceTarget:
      if (!std::isfinite(request.force_n)) return reject(RejectReason::kNonFinite, "force target is not finite");
      cmd.force_n = request.force_n;
      break;

    case CommandKind::kEnable:
    case CommandKind::kDisable:
    case CommandKind::kQuickStop:
    case CommandKind::kFaultReset:
    case CommandKind::kMoveCartesian:
    case CommandKind::kForceClear:
    case CommandKind::kIdentify:
      break;
  }
  if (context.motion_check && motion_kind(kind)) {
    std::string why = context.motion_check(cmd);
    if (!why.empty()) return reject(RejectReason::kOutOfLimits, std::move(why));
  }
  if (context.identify_check && kind == CommandKind::kIdentify) {
    RejectReason reason = RejectReason::kWrongState;
    std::string why = context.identify_check(cmd, reason);
    if (!why.empty()) return reject(reason, std::move(why));
  }
  if (context.state_check) {
    std::string why = context.state_check(cmd);
    if (!why.empty()) return reject(RejectReason::kWrongState, std::move(why));
  }
  // The law's own rules (the discrete-time rule for gains, the torque limits' reach for a
  // force) are, after the state check has found the impedance in use, the owner's to check: refused as out of limits.
  if (context.impedance_check && impedance_kind(kind)) {
    std::string why = context.impedance_check(cmd);
    if (!why.empty()) return reject(RejectReason::kOutOfLimits, std::move(why));
  }
  return out;
}

SequenceTracker::SequenceTracker(std::size_t max_clients) : max_clients_(max_clients > 0 ? max_clients : 1) {
  entries_.reserve(max_clients_);
}

SequenceTracker::Entry* SequenceTracker::find(const std::string& client_id) {
  for (auto& e : entries_) {
    if (e.client_id == client_id) return &e;
  }
  return nullptr;
}

SequenceTracker::Status SequenceTracker::advance(const std::string& client_id, std::uint64_t sequence,
                                                 std::uint64_t request_id) {
  ++clock_;
  if (Entry* e = find(client_id)) {
    e->last_used = clock_;
    if (sequence == e->last_sequence && request_id == e->last_request_id) return Status::kRepeat;
    if (sequence <= e->last_sequence) return Status::kStale;
    lost_ += sequence - e->last_sequence - 1;
    e->last_sequence = sequence;
    e->last_request_id = request_id;
    e->has_reply = false;
    return Status::kFresh;
  }
  if (sequence == 0) return Status::kStale;
  if (entries_.size() == max_clients_) {
    auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                   [](const Entry& a, const Entry& b) { return a.last_used < b.last_used; });
    entries_.erase(oldest);
  }
  // A client seen for the first time (or again after being forgotten) starts a fresh record:
  // numbers below its first one are not counted as lost.
  Entry e;
  e.client_id = client_id;
  e.last_sequence = sequence;
  e.last_request_id = request_id;
  e.last_used = clock_;
  entries_.push_back(std::move(e));
  return Status::kFresh;
}

void SequenceTracker::remember_reply(const std::string& client_id, const Reply& reply) {
  if (Entry* e = find(client_id)) {
    e->reply = reply;
    e->has_reply = true;
  }
}

const Reply* SequenceTracker::last_reply(const std::string& client_id) const {
  for (const auto& e : entries_) {
    if (e.client_id == client_id) return e.has_reply ? &e.reply : nullptr;
  }
  return nullptr;
}

}  // namespace motion::dds
