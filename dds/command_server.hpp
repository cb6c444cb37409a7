#pragma once

#include <functional>
#include <memory>

#include "dds/command_types.hpp"
#include "dds/command_validation.hpp"
#include "dds/dds_config.hpp"
#include "dds/participant.hpp"

namespace motion::dds {

/// Takes motiond/command, validates each request and answers on motiond/reply.
///
/// Threads: Fast DDS's receive threads only signal; one worker thread owned by this object takes
/// the samples, validates and calls the handler, so the handler always runs on that one thread
/// (a valid single producer for an SPSC queue into the cycle). Memory is bounded: the reader
/// holds at most CommandConfig::history samples (a flood overwrites the oldest, counted as lost
/// through the clients' sequence gaps) and the sequence table at most max_clients entries.
class CommandServer {
 public:
  /// Called on the worker thread with each accepted command. Return false if it could not be
  /// queued (RT queue full): the client then gets RejectReason::kBusy. Must not block.
  using Handler = std::function<bool(const Command&)>;

  /// Called on the worker thread with every reply sent, accepted or not (for the daemon's log).
  using ReplyObserver = std::function<void(const CommandRequest&, const Reply&)>;

  CommandServer(Participant& participant, const CommandConfig& config, ValidationContext context, Handler handler,
                ReplyObserver observer = {});
  ~CommandServer();
  CommandServer(const CommandServer&) = delete;
  CommandServer& operator=(const CommandServer&) = delete;

  /// The group state validation checks against. Any thread; lock-free (one atomic).
  void set_group_state(GroupState state) noexcept;

  /// Replaces the whole context (axes, limits, laws). Any thread; takes a mutex shared only with
  /// the worker thread.
  void set_context(ValidationContext context);

  CommandCounters counters() const noexcept;

  /// Command writers currently matched (clients that can reach this server).
  int matched_writers() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace motion::dds
