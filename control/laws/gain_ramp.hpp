#pragma once

namespace motion::control {

/// One gain that changes bumplessly: a new value is reached linearly over a fixed time from
/// wherever the gain stands when the change is commanded (also in the middle of a ramp), so
/// the torque it scales moves by at most |Δgain|·|error|·dt/ramp per cycle instead of jumping.
/// RT-safe, allocation-free.
class GainRamp {
 public:
  void reset(double value) noexcept {
    from_ = to_ = value_ = value;
    elapsed_s_ = ramp_s_ = 0.0;
  }
  void set(double target, double ramp_s) noexcept {
    from_ = value_;
    to_ = target;
    elapsed_s_ = 0.0;
    ramp_s_ = ramp_s;
  }
  /// Advances by dt and returns the gain for this cycle.
  double step(double dt_s) noexcept {
    elapsed_s_ += dt_s;
    value_ = elapsed_s_ >= ramp_s_ ? to_ : from_ + (to_ - from_) * (elapsed_s_ / ramp_s_);
    return value_;
  }
  double value() const noexcept { return value_; }
  double target() const noexcept { return to_; }
  bool ramping() const noexcept { return value_ != to_; }

 private:
  double from_ = 0.0, to_ = 0.0, value_ = 0.0;
  double elapsed_s_ = 0.0, ramp_s_ = 0.0;
};

}  // namespace motion::control
