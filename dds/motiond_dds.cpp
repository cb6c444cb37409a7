#include "dds/motiond_dds.hpp"

namespace motion::dds {

namespace {
std::vector<std::string> names_of(const ValidationContext& context) {
  std::vector<std::string> names;
  for (const auto& a : context.axes) names.push_back(a.name);
  return names;
}
}  // namespace

MotiondDds::MotiondDds(const MotiondDdsSetup& setup, CommandServer::Handler handler, CommandServer::ReplyObserver observer)
    : participant_(std::make_unique<Participant>(setup.participant)),
      publisher_(std::make_unique<TelemetryPublisher>(*participant_, setup.telemetry, names_of(setup.validation), setup.period_ns)),
      commands_(std::make_unique<CommandServer>(*participant_, setup.commands, setup.validation, std::move(handler),
                                                std::move(observer))),
      last_state_(setup.validation.state) {}

// Command server first (its worker may still be replying), then the writers, then the participant.
MotiondDds::~MotiondDds() {
  commands_.reset();
  publisher_.reset();
  participant_.reset();
}

void MotiondDds::publish_cycle(const CycleTelemetry& cycle) {
  if (cycle.group_state != last_state_) {
    commands_->set_group_state(cycle.group_state);
    last_state_ = cycle.group_state;
  }
  publisher_->publish_cycle(cycle);
}

void MotiondDds::publish_event(const rt::Event& event) { publisher_->publish_event(event); }

bool MotiondDds::stats_due(rt::Nanos now) noexcept { return publisher_->stats_due(now); }

void MotiondDds::publish_stats(const StatsReport& report) { publisher_->publish_stats(report, commands_->counters()); }

void MotiondDds::flush() { publisher_->flush(); }

PublisherCounters MotiondDds::publisher_counters() const noexcept { return publisher_->counters(); }

CommandCounters MotiondDds::command_counters() const noexcept { return commands_->counters(); }

}  // namespace motion::dds
