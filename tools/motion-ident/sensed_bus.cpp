#include "tools/motion-ident/sensed_bus.hpp"

#include <stdexcept>

namespace motion::ident_tool {

SensedBus::SensedBus(std::unique_ptr<drivers::Bus> inner, const FeedbackErrors& errors)
    : inner_(std::move(inner)), errors_(errors), rng_(errors.seed) {
  if (!inner_) throw std::invalid_argument("sensed bus: no bus");
  if (errors_.delay_cycles < 0 || errors_.delay_cycles > kMaxDelay) {
    throw std::invalid_argument("sensed bus: delay must be 0.." + std::to_string(kMaxDelay) + " cycles");
  }
  inner_image_.axis_count = inner_->axis_count();
}

void SensedBus::activate() {
  inner_->activate();
  received_ = 0;
}

drivers::BusStatus SensedBus::receive(rt::Nanos t_k, drivers::ProcessImage& image, drivers::EventSink& events) noexcept {
  const drivers::BusStatus status = inner_->receive(t_k, inner_image_, events);
  const std::size_t slots = ring_.size();
  ring_[received_ % slots] = inner_image_.feedback;
  // Until the delay line has filled, the oldest sample there is stands in.
  const std::uint64_t delay = std::min<std::uint64_t>(static_cast<std::uint64_t>(errors_.delay_cycles), received_);
  const Feedback& delayed = ring_[(received_ - delay) % slots];
  ++received_;
  image.axis_count = inner_image_.axis_count;
  for (std::size_t i = 0; i < image.axis_count; ++i) {
    image.feedback[i] = delayed[i];
    image.feedback[i].torque_nm += errors_.torque_bias_nm[i] + errors_.torque_noise_nm[i] * noise_(rng_);
    image.feedback[i].received_ns = t_k;
  }
  return status;
}

drivers::BusStatus SensedBus::transmit(rt::Nanos t_k, const drivers::ProcessImage& image, drivers::EventSink& events) noexcept {
  inner_image_.command = image.command;
  return inner_->transmit(t_k, inner_image_, events);
}

}  // namespace motion::ident_tool
