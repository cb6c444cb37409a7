#include "dds/motion_client.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <random>
#include <stdexcept>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "dds/qos.hpp"
#include "dds/wire_conversion.hpp"
#include "motiondPubSubTypes.h"

namespace motion::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr auto kRetryInterval = std::chrono::milliseconds(200);

std::string default_client_id() {
  std::random_device rd;
  return "motionctl-" + std::to_string(::getpid()) + "-" + std::to_string(rd() & 0xFFFFFFu);
}

// A listener that forwards data_available to one function.
class Forward : public fdds::DataReaderListener {
 public:
  explicit Forward(std::function<void(fdds::DataReader*)> f) : f_(std::move(f)) {}
  void on_data_available(fdds::DataReader* reader) override { f_(reader); }

 private:
  std::function<void(fdds::DataReader*)> f_;
};

}  // namespace

struct MotionClient::Impl {
  Participant& participant;
  Options options;
  std::string client_id;
  std::uint64_t next_sequence = 1;
  std::uint64_t next_request_id = 0;  // random start: unique to this client instance

  mutable std::mutex mutex;
  std::condition_variable changed;
  std::optional<StatsSample> stats;
  std::optional<StateSample> state;
  std::vector<rt::Event> events;
  std::vector<Reply> replies;  // unmatched replies for this client, bounded below
  std::atomic<std::uint64_t> batches{0};

  Forward state_listener{[this](fdds::DataReader* r) { on_state(r); }};
  Forward stats_listener{[this](fdds::DataReader* r) { on_stats(r); }};
  Forward events_listener{[this](fdds::DataReader* r) { on_events(r); }};
  Forward reply_listener{[this](fdds::DataReader* r) { on_reply(r); }};

  fdds::DataReader* state_reader = nullptr;
  fdds::DataReader* stats_reader = nullptr;
  fdds::DataReader* events_reader = nullptr;
  fdds::DataReader* reply_reader = nullptr;
  fdds::DataWriter* command_writer = nullptr;

  Impl(Participant& p, Options o) : participant(p), options(std::move(o)) {
    client_id = options.client_id.empty() ? default_client_id() : options.client_id;
    std::random_device rd;
    next_request_id = (static_cast<std::uint64_t>(rd()) << 32) | rd();
    auto* sub = p.subscriber();
    const auto mask = fdds::StatusMask::data_available();
    state_reader = sub->create_datareader(p.topic(topic::kState, fdds::TypeSupport(new msg::StateBatchPubSubType())),
                                          qos::state_reader(options.reliable_state, options.state_depth), &state_listener, mask);
    stats_reader = sub->create_datareader(p.topic(topic::kStats, fdds::TypeSupport(new msg::StatsPubSubType())),
                                          qos::stats_reader(), &stats_listener, mask);
    events_reader = sub->create_datareader(p.topic(topic::kEvents, fdds::TypeSupport(new msg::EventPubSubType())),
                                           qos::events_reader(options.event_history), &events_listener, mask);
    reply_reader = sub->create_datareader(p.topic(topic::kReply, fdds::TypeSupport(new msg::ReplyPubSubType())),
                                          qos::reply_reader(32), &reply_listener, mask);
    if (!state_reader || !stats_reader || !events_reader || !reply_reader) {
      teardown();
      throw std::runtime_error("dds: cannot create the client's readers (permissions?)");
    }
    // With access control, a participant without the right to publish commands is refused here;
    // that is the expected outcome for a read-only identity, not an error.
    if (!options.commands) return;
    try {
      command_writer = p.publisher()->create_datawriter(
          p.topic(topic::kCommand, fdds::TypeSupport(new msg::CommandPubSubType())), qos::request_writer(8));
    } catch (const std::runtime_error&) {
      command_writer = nullptr;
    }
  }

  void teardown() {
    for (auto* r : {state_reader, stats_reader, events_reader, reply_reader}) {
      if (r == nullptr) continue;
      r->set_listener(nullptr);
      participant.subscriber()->delete_datareader(r);
    }
    if (command_writer) participant.publisher()->delete_datawriter(command_writer);
  }

  void on_state(fdds::DataReader* r) {
    msg::StateBatch wire;
    fdds::SampleInfo info;
    while (r->take_next_sample(&wire, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      StateSample s = from_wire(wire);
      batches.fetch_add(1, std::memory_order_relaxed);
      if (options.on_state) options.on_state(s);
      {
        std::lock_guard<std::mutex> lock(mutex);
        state = std::move(s);
      }
      changed.notify_all();
    }
  }

  void on_stats(fdds::DataReader* r) {
    msg::Stats wire;
    fdds::SampleInfo info;
    while (r->take_next_sample(&wire, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      StatsSample s = from_wire(wire);
      {
        std::lock_guard<std::mutex> lock(mutex);
        stats = std::move(s);
      }
      changed.notify_all();
    }
  }

  void on_events(fdds::DataReader* r) {
    msg::Event wire;
    fdds::SampleInfo info;
    while (r->take_next_sample(&wire, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      rt::Event e = from_wire(wire);
      if (options.on_event) options.on_event(e);
      std::lock_guard<std::mutex> lock(mutex);
      events.push_back(e);
    }
    changed.notify_all();
  }

  void on_reply(fdds::DataReader* r) {
    msg::Reply wire;
    fdds::SampleInfo info;
    while (r->take_next_sample(&wire, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || wire.client_id().to_string() != client_id) continue;
      std::lock_guard<std::mutex> lock(mutex);
      if (replies.size() >= 64) replies.erase(replies.begin());
      replies.push_back(from_wire(wire));
    }
    changed.notify_all();
  }

  bool command_matched() const {
    if (command_writer == nullptr) return true;
    fdds::SubscriptionMatchedStatus reply_status;
    reply_reader->get_subscription_matched_status(reply_status);
    fdds::PublicationMatchedStatus status;
    command_writer->get_publication_matched_status(status);
    return status.current_count > 0 && reply_status.current_count > 0;
  }
};

MotionClient::MotionClient(Participant& participant, Options options)
    : impl_(std::make_unique<Impl>(participant, std::move(options))) {}

MotionClient::~MotionClient() { impl_->teardown(); }

bool MotionClient::wait_for_daemon(rt::Nanos timeout) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(timeout);
  std::unique_lock<std::mutex> lock(impl_->mutex);
  for (;;) {
    const bool have_stats = impl_->stats.has_value();
    // Never into DDS with our mutex held: a reader's listener holds the reader's own lock while
    // it takes ours (on_reply), and the matched-status query takes that reader lock — the two
    // orders deadlocked a client that waited while a reply arrived.
    lock.unlock();
    const bool matched = have_stats && impl_->command_matched();
    lock.lock();
    if (matched) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    // Matching is not signalled through `changed`, so poll it at a short interval.
    impl_->changed.wait_for(lock, std::chrono::milliseconds(20));
  }
}

bool MotionClient::can_command() const noexcept { return impl_->command_writer != nullptr; }

std::optional<Reply> MotionClient::send(CommandRequest request, rt::Nanos timeout) {
  Impl& m = *impl_;
  if (m.command_writer == nullptr) return std::nullopt;
  request.client_id = m.client_id;
  request.request_id = m.next_request_id++;
  request.sequence = m.next_sequence++;
  msg::Command wire = to_wire(request);
  if (!m.command_writer->write(&wire)) return std::nullopt;

  // A command written while the daemon's reader has not yet matched this writer is lost to it
  // (a volatile reader gets nothing written before it matched). So the same request, same
  // sequence number and request id, is sent again until a reply comes; the daemon recognises
  // the repeat and answers it from its memory without executing it twice.
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::nanoseconds(timeout);
  auto next_retry = start + kRetryInterval;
  std::unique_lock<std::mutex> lock(m.mutex);
  for (;;) {
    for (auto it = m.replies.begin(); it != m.replies.end(); ++it) {
      if (it->request_id != request.request_id) continue;
      Reply r = *it;
      m.replies.erase(it);
      return r;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return std::nullopt;
    if (now >= next_retry) {
      lock.unlock();
      m.command_writer->write(&wire);
      lock.lock();
      next_retry = now + kRetryInterval;
      continue;
    }
    m.changed.wait_until(lock, std::min(deadline, next_retry));
  }
}

std::optional<StatsSample> MotionClient::latest_stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

std::optional<StateSample> MotionClient::latest_state() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->state;
}

std::vector<rt::Event> MotionClient::events() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->events;
}

std::uint64_t MotionClient::state_batches() const noexcept { return impl_->batches.load(std::memory_order_relaxed); }

const std::string& MotionClient::client_id() const noexcept { return impl_->client_id; }

}  // namespace motion::dds
