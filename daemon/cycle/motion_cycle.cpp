#include "daemon/cycle/motion_cycle.hpp"

namespace motion::daemon {

MotionCycle::MotionCycle(std::vector<std::unique_ptr<drivers::Bus>> buses, std::vector<std::unique_ptr<AxisGroup>> groups)
    : buses_(std::move(buses)),
      images_(buses_.size()),
      groups_(std::move(groups)),
      commands_(std::make_unique<CommandQueue>()),
      remote_commands_(std::make_unique<CommandQueue>()),
      samples_(std::make_unique<SampleQueue>()) {
  for (std::size_t i = 0; i < buses_.size(); ++i) {
    images_[i].axis_count = buses_[i]->axis_count();
    diagnostics_.push_back(std::make_unique<rt::LatestValue<rt::BusDiagnostics>>());
  }
}

void MotionCycle::activate() {
  for (auto& bus : buses_) bus->activate();
}

void MotionCycle::deactivate() noexcept {
  for (auto& bus : buses_) bus->deactivate();
}

bool MotionCycle::run_cycle(const rt::CycleTiming& timing, rt::PhaseTimes& phases) noexcept {
  events_.begin_cycle(timing.cycle, timing.t_k);
  events_.set_source(rt::EventSource::kLoop, 0);
  if (timing.consecutive_overruns > 0) {
    const auto late = rt::lateness_bytes(timing.overrun_late_ns);
    events_.post(rt::Severity::kWarning, rt::EventCode::kOverrun, -1, timing.consecutive_overruns, timing.overrun_limit,
                 late.data(), late.size());
  }

  const rt::Nanos t0 = timing.work_start;
  bool bus_fault = false;
  bool buses_ok = true;
  for (std::size_t i = 0; i < buses_.size(); ++i) {
    events_.set_source(rt::EventSource::kBus, i);
    const drivers::BusStatus status = buses_[i]->receive(timing.t_k, images_[i], events_);
    bus_fault = status == drivers::BusStatus::kFault || bus_fault;
    buses_ok = buses_ok && status == drivers::BusStatus::kOk;
  }
  if (diagnostics_due_ == 0) {
    // The slots start at their defaults and a bus fills the same fields every time.
    for (std::size_t i = 0; i < buses_.size(); ++i) {
      rt::BusDiagnostics& slot = diagnostics_[i]->write_slot();
      slot.reported = false;
      buses_[i]->fill_diagnostics(slot);
      diagnostics_[i]->publish();
    }
    diagnostics_due_ = diagnostics_every_;
  }
  --diagnostics_due_;
  const bool clean = buses_ok && timing.consecutive_overruns == 0;
  if (clean) clean_cycles_.store(clean_cycles_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  buses_ok_.store(buses_ok, std::memory_order_relaxed);
  const rt::Nanos t1 = rt::monotonic_now();

  events_.set_source(rt::EventSource::kGroup, 0);
  if (timing.shutdown_requested && !shutdown_sent_) {
    shutdown_sent_ = true;
    for (auto& g : groups_) {
      events_.set_source(rt::EventSource::kGroup, g->params().index);
      GroupCommand shutdown;
      shutdown.type = GroupCommand::Type::kShutdown;
      shutdown.group = g->params().index;
      g->apply(shutdown, timing.t_k, events_);
    }
  }
  // Local commands (e-stop) first; each queue has one producer, so there are two.
  GroupCommand command;
  for (CommandQueue* queue : {commands_.get(), remote_commands_.get()}) {
    for (std::size_t n = 0; n < kMaxCommandsPerCycle && queue->try_pop(command); ++n) {
      if (command.group < groups_.size()) {
        // A fault reset also clears what the buses latched (an EtherCAT segment's lost frames).
        if (command.type == GroupCommand::Type::kFaultReset) {
          for (auto& bus : buses_) bus->acknowledge_faults();
        }
        events_.set_source(rt::EventSource::kGroup, command.group);
        groups_[command.group]->apply(command, timing.t_k, events_);
      }
    }
  }
  bool all_finished = true;
  for (auto& g : groups_) {
    events_.set_source(rt::EventSource::kGroup, g->params().index);
    g->cycle(timing, bus_fault, events_);
    all_finished = all_finished && g->finished();
  }
  const rt::Nanos t2 = rt::monotonic_now();

  for (std::size_t i = 0; i < buses_.size(); ++i) {
    events_.set_source(rt::EventSource::kBus, i);
    buses_[i]->transmit(timing.t_k, images_[i], events_);
  }

  for (auto& g : groups_) {
    g->fill_sample(timing, sample_);
    samples_->try_push(sample_);  // a full ring drops and counts; the cycle never waits
    if (recorder_ != nullptr) recorder_->record(sample_);
  }
  phases.ns[static_cast<std::size_t>(rt::Phase::kReceive)] = t1 - t0;
  phases.ns[static_cast<std::size_t>(rt::Phase::kControl)] = t2 - t1;
  // Transmit runs on to the end of the work (the samples' hand-off); the loop closes it.
  phases.open_phase = static_cast<int>(rt::Phase::kTransmit);
  phases.open_since = t2;
  return !all_finished;
}

}  // namespace motion::daemon
