#include "dds/command_server.hpp"

#include <time.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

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

rt::Nanos monotonic_now() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<rt::Nanos>(ts.tv_sec) * rt::kNanosPerSecond + ts.tv_nsec;
}

}  // namespace

struct CommandServer::Impl : public fdds::DataReaderListener {
  Participant& participant;
  CommandConfig config;
  Handler handler;
  ReplyObserver observer;
  fdds::DataReader* reader = nullptr;
  fdds::DataWriter* writer = nullptr;

  std::mutex context_mutex;
  ValidationContext context;
  std::atomic<std::uint8_t> group_state{0};

  SequenceTracker sequences;  // worker thread only

  // The counters are read by other threads (stats), written by the worker only.
  std::atomic<std::uint64_t> received{0}, accepted{0}, rejected{0}, lost{0};

  std::mutex wake_mutex;
  std::condition_variable wake;
  bool pending = false;
  bool stop = false;
  std::thread worker;

  Impl(Participant& p, const CommandConfig& c, ValidationContext ctx, Handler h, ReplyObserver o)
      : participant(p), config(c), handler(std::move(h)), observer(std::move(o)), context(std::move(ctx)),
        sequences(static_cast<std::size_t>(c.max_clients > 0 ? c.max_clients : 1)) {
    if (config.history < 1) throw std::invalid_argument("commands: history must be >= 1");
    if (!handler) throw std::invalid_argument("commands: no handler");
    group_state.store(static_cast<std::uint8_t>(context.state), std::memory_order_relaxed);
    writer = p.publisher()->create_datawriter(p.topic(topic::kReply, fdds::TypeSupport(new msg::ReplyPubSubType())),
                                              qos::reply_writer(config.history));
    if (writer == nullptr) throw std::runtime_error("dds: cannot create the reply writer");
    reader = p.subscriber()->create_datareader(p.topic(topic::kCommand, fdds::TypeSupport(new msg::CommandPubSubType())),
                                               qos::request_reader(config.history), this,
                                               fdds::StatusMask::data_available());
    if (reader == nullptr) {
      p.publisher()->delete_datawriter(writer);
      throw std::runtime_error("dds: cannot create the command reader");
    }
    worker = std::thread([this] { run(); });
  }

  ~Impl() override {
    {
      std::lock_guard<std::mutex> lock(wake_mutex);
      stop = true;
    }
    wake.notify_one();
    worker.join();
    reader->set_listener(nullptr);
    participant.subscriber()->delete_datareader(reader);
    participant.publisher()->delete_datawriter(writer);
  }

  void on_data_available(fdds::DataReader*) override {
    {
      std::lock_guard<std::mutex> lock(wake_mutex);
      pending = true;
    }
    wake.notify_one();
  }

  void run() {
    msg::Command wire;
    fdds::SampleInfo info;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(wake_mutex);
        // The timeout is a safety net: a notification lost between Fast DDS's status handling
        // and this thread costs at most one poll interval, never a stuck command.
        wake.wait_for(lock, std::chrono::milliseconds(20), [this] { return pending || stop; });
        if (stop) return;
        pending = false;
      }
      while (reader->take_next_sample(&wire, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        process(from_wire(wire));
      }
    }
  }

  void send(const Reply& reply) {
    msg::Reply out = to_wire(reply);
    writer->write(&out);
  }

  void process(const CommandRequest& request) {
    const auto status = sequences.advance(request.client_id, request.sequence, request.request_id);
    if (status == SequenceTracker::Status::kRepeat) {
      // A retransmission: answer again, execute nothing. If the first is still being handled
      // (no reply stored yet) the client's next retry gets the answer.
      if (const Reply* previous = sequences.last_reply(request.client_id)) send(*previous);
      return;
    }
    received.fetch_add(1, std::memory_order_relaxed);
    Reply reply;
    reply.client_id = request.client_id;
    reply.request_id = request.request_id;

    Verdict verdict;
    if (status == SequenceTracker::Status::kStale) {
      verdict.reason = RejectReason::kStaleSequence;
      verdict.message = "sequence " + std::to_string(request.sequence) + " is not above the last one of client '" +
                        request.client_id + "'";
    } else {
      lost.store(sequences.lost(), std::memory_order_relaxed);
      std::lock_guard<std::mutex> lock(context_mutex);
      context.state = static_cast<GroupState>(group_state.load(std::memory_order_acquire));
      verdict = validate_command(request, context);
    }
    if (verdict.accepted()) {
      verdict.command.received = monotonic_now();
      if (!handler(verdict.command)) {
        verdict.reason = RejectReason::kBusy;
        verdict.message = "command queue full";
      }
    }
    reply.accepted = verdict.accepted();
    reply.reason = verdict.reason;
    reply.message = reply.accepted ? std::string("accepted") : verdict.message;
    (reply.accepted ? accepted : rejected).fetch_add(1, std::memory_order_relaxed);

    if (status == SequenceTracker::Status::kFresh) sequences.remember_reply(request.client_id, reply);
    send(reply);
    if (observer) observer(request, reply);
  }
};

CommandServer::CommandServer(Participant& participant, const CommandConfig& config, ValidationContext context,
                             Handler handler, ReplyObserver observer)
    : impl_(std::make_unique<Impl>(participant, config, std::move(context), std::move(handler), std::move(observer))) {}

CommandServer::~CommandServer() = default;

void CommandServer::set_group_state(GroupState state) noexcept {
  // Release pairs with the worker's acquire: a state published here is the one it validates with.
  impl_->group_state.store(static_cast<std::uint8_t>(state), std::memory_order_release);
}

void CommandServer::set_context(ValidationContext context) {
  std::lock_guard<std::mutex> lock(impl_->context_mutex);
  impl_->group_state.store(static_cast<std::uint8_t>(context.state), std::memory_order_release);
  impl_->context = std::move(context);
}

CommandCounters CommandServer::counters() const noexcept {
  CommandCounters c;
  c.received = impl_->received.load(std::memory_order_relaxed);
  c.accepted = impl_->accepted.load(std::memory_order_relaxed);
  c.rejected = impl_->rejected.load(std::memory_order_relaxed);
  c.lost = impl_->lost.load(std::memory_order_relaxed);
  return c;
}

int CommandServer::matched_writers() const {
  fdds::SubscriptionMatchedStatus status;
  impl_->reader->get_subscription_matched_status(status);
  return status.current_count;
}

}  // namespace motion::dds
