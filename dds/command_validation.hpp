#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dds/command_types.hpp"

namespace motion::dds {

/// One axis as command validation needs it (from config: soft limits and v/a/j bounds).
struct AxisLimits {
  std::string name;
  double position_min_rad = 0.0;
  double position_max_rad = 0.0;
  double velocity_limit_rad_s = 0.0;
  double acceleration_limit_rad_s2 = 0.0;
  double jerk_limit_rad_s3 = 0.0;
};

/// Everything a command is checked against: plain values the daemon provides.
struct ValidationContext {
  std::vector<AxisLimits> axes;           ///< the group's axes, in group order
  GroupState state = GroupState::kDisabled;
  std::vector<std::string> laws{"pid"};   ///< law names set-law accepts
  std::string group;                      ///< the group's name (a command naming another is refused)
  rt::Nanos max_jog_deadline_ns = 500 * rt::kNanosPerMilli;
  /// The owner's last word on a motion command that passed every check above (e.g. whether a
  /// trajectory can be followed within the limits from where the group is, whether a Cartesian
  /// line stays within reach): a non-empty message refuses it with kOutOfLimits. It may complete
  /// the command with what it found (a Cartesian line's duration and start). Runs on the
  /// validating thread; may be empty.
  std::function<std::string(Command&)> motion_check;
  /// The owner's word on whether the group, as it is now, can take a command that passed every
  /// check above, for what only the owner knows (e.g. set-gains needs the law in use to take
  /// gains): a non-empty message refuses it with kWrongState. Validating thread; may be empty.
  std::function<std::string(const Command&)> state_check;
  /// Impedance and force commands, after state_check: the impedance law's own rules (the
  /// discrete-time rule for new gains, the torque limits' reach for a force target, naming the
  /// joint); empty = fine, else why (refused as kOutOfLimits). Unset: not checked.
  std::function<std::string(const Command&)> impedance_check;
  /// An identify command that passed the checks above, before state_check: what only the owner
  /// knows (the group's model is a chain it can identify, no identification is running, the
  /// output path is writable). Empty = fine, else why, with `reason` set (kWrongState unless
  /// changed). Unset: not checked.
  std::function<std::string(const Command&, RejectReason& reason)> identify_check;
};

/// The outcome of validating one request: either an accepted Command, or a reason and a
/// human-readable message naming the offending field.
struct Verdict {
  RejectReason reason = RejectReason::kNone;
  std::string message;
  Command command;

  bool accepted() const noexcept { return reason == RejectReason::kNone; }
};

/// Checks one request against the context, without the sequence check (see SequenceTracker).
/// Order: kind, state, axes, finiteness, limits, so the first reason is the most basic one.
/// Not RT (allocates the message); the accepted Command is what crosses into the cycle.
Verdict validate_command(const CommandRequest& request, const ValidationContext& context);

/// Remembers each client's last sequence number so a replayed or reordered command is refused.
/// Holds at most `max_clients`; the least recently seen client is forgotten first, so the
/// memory stays bounded whatever the clients do (a forgotten client starts afresh). Sequence
/// numbers start at 1. Not thread-safe: one owner thread.
class SequenceTracker {
 public:
  explicit SequenceTracker(std::size_t max_clients = 64);

  enum class Status : std::uint8_t {
    kFresh,   ///< above the client's last number (or a new client): process it
    kRepeat,  ///< the client's last number with the same request id: a retransmission
    kStale,   ///< anything else at or below the last number
  };

  /// Classifies a request. A fresh one is recorded, and any numbers it skipped count as lost().
  Status advance(const std::string& client_id, std::uint64_t sequence, std::uint64_t request_id);

  /// Stores the reply to the client's last request, for answering its retransmissions.
  void remember_reply(const std::string& client_id, const Reply& reply);
  /// The reply stored for the client's last request, if any.
  const Reply* last_reply(const std::string& client_id) const;

  std::uint64_t lost() const noexcept { return lost_; }
  std::size_t clients() const noexcept { return entries_.size(); }

 private:
  struct Entry {
    std::string client_id;
    std::uint64_t last_sequence = 0;
    std::uint64_t last_request_id = 0;
    std::uint64_t last_used = 0;
    bool has_reply = false;
    Reply reply;
  };
  Entry* find(const std::string& client_id);
  std::size_t max_clients_;
  std::vector<Entry> entries_;
  std::uint64_t clock_ = 0;
  std::uint64_t lost_ = 0;
};

}  // namespace motion::dds
