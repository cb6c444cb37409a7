#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>

#include "drivers/bus.hpp"

namespace motion::ident_tool {

/// What a real drive's feedback adds to a simulated one: a torque reading with white noise and a
/// constant bias (the current sensor's offset), and the bus's transport delay, whole cycles
/// between the drive's sample and the master's receipt (an EtherCAT frame carries the inputs
/// latched at the previous cycle's SYNC).
struct FeedbackErrors {
  std::array<double, drivers::kMaxAxes> torque_noise_nm{};  ///< standard deviation per sample
  std::array<double, drivers::kMaxAxes> torque_bias_nm{};
  int delay_cycles = 0;  ///< 0 … kMaxDelay
  std::uint64_t seed = 1;
};

/// A bus seen through FeedbackErrors: receive() reads the inner bus and hands the cycle the
/// feedback of `delay_cycles` cycles ago with the torque reading disturbed; transmit() passes
/// the commands through. RT-safe in the cycle (fixed ring, no allocation).
class SensedBus final : public drivers::Bus {
 public:
  static constexpr int kMaxDelay = 8;

  SensedBus(std::unique_ptr<drivers::Bus> inner, const FeedbackErrors& errors);

  const std::string& name() const noexcept override { return inner_->name(); }
  std::size_t axis_count() const noexcept override { return inner_->axis_count(); }
  void activate() override;
  void deactivate() noexcept override { inner_->deactivate(); }
  drivers::BusStatus receive(rt::Nanos t_k, drivers::ProcessImage& image, drivers::EventSink& events) noexcept override;
  drivers::BusStatus transmit(rt::Nanos t_k, const drivers::ProcessImage& image, drivers::EventSink& events) noexcept override;

 private:
  using Feedback = std::array<drivers::AxisFeedback, drivers::kMaxAxes>;

  std::unique_ptr<drivers::Bus> inner_;
  FeedbackErrors errors_;
  drivers::ProcessImage inner_image_;
  std::array<Feedback, kMaxDelay + 1> ring_{};
  std::uint64_t received_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace motion::ident_tool
